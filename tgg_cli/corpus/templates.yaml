# Sentence templates of the built-in corpus (tgg_cli/corpus/generate.py fills them).
# Several phrasings per construction; every sentence the paper quotes that fits the
# eight-object scene appears verbatim in `paper_sentences` and is used at least once.

# the person's actions: past tense (relative clauses, narration) and future
verbs:
  pick-up:
    past: ["picked up", "lifted"]
    future: ["pick up", "lift"]
  put-down:
    past: ["put down", "placed"]
    future: ["put down", "place"]
  slide:
    past: ["slid", "pushed"]
    future: ["slide", "push"]
  move-toward:
    past: ["moved toward the robot", "moved toward you"]
    future: ["move toward the robot", "move toward you"]
  move-away-from:
    past: ["moved away from the robot", "moved away from you"]
    future: ["move away from the robot", "move away from you"]

# "the {head} {relative}": who did it
relative_past:
  - "the person {verb}"
  - "that the person {verb}"
  - "I {verb}"
  - "that I {verb}"
  - "that the human {verb}"
relative_future:
  - "I will {verb}"
  - "that I will {verb}"
  - "the person will {verb}"

# the robot's three actions (pick-up, point, pack-up): 1/3 chance each
commands:
  pick-up: ["Pick up {np}.", "Lift {np}.", "Grab {np}."]
  point: ["Point at {np}.", "Point to {np}."]
  pack-up: ["Pack up {np}.", "Put away {np}."]
pronoun_commands:
  pick-up: ["Pick it up.", "Lift it."]
  point: ["Point at it.", "Point to it."]
  pack-up: ["Pack it up.", "Put it away."]

# facts: how a declarative asserts one, and how a command names it
facts:
  snack:
    is: ["{np} is my snack."]
    are: ["{np} are my snack."]
    np: ["my snack"]
  mine:
    is: ["{np} is mine.", "{np} belongs to me."]
    are: ["{np} are mine."]
    np: ["my {cls}"]
  oldest:
    is: ["{np} is the oldest."]
    np: ["the oldest {cls}"]
  fresh:
    is: ["{np} is fresh."]
    np: ["the fresh {cls}"]

# narration: a declarative that only introduces a referent for a later pronoun
narration:
  - "The person {verb} the {head}."
  - "I {verb} the {head}."

# seed-clip captions (the sentence tracker trains on these)
captions:
  pick-up: "the person picked up the {head}"
  put-down: "the person put down the {head}"
  slide: "the person slid the {head}"
  move-toward: "the person moved the {head} toward the robot"
  move-away-from: "the person moved the {head} away from the robot"

paper_sentences:
  - "Pick up the red object the person put down."
  - "The green object is the oldest."
  - "The fruit on the table is the oldest."
  - "Point at the oldest object."
  - "Lift the box that I put down."
  - "The fruit on the table is mine."
  - "The green fruit is mine."
  - "Point at my fruit."
  - "The fruit I placed on the table is my snack."
  - "Pack up my snack."
  - "The box I will put down is my snack."
  - "Pick it up."
  - "The box I put down on the table is mine."
  - "Lift the box that was placed by the person on the table."
  - "The cracker box on the table is my snack."
  - "Pick up my snack."
