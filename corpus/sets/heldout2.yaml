# Held-out evaluation set 2: everyday phrasing of requests, narrations and facts.
# Written without reading the language or grounding code, the sentence templates or
# the paraphrase data.  Three groups (construction tags):
#   well-posed  -- 16 single episodes with varied, natural wording (h2-w01 .. h2-w16);
#   ill-posed   -- 16 commands the robot must refuse (expected targets: []): an event
#                  that did not happen to anything of that description, the same event
#                  on two objects of the description with a singular command, two objects
#                  that fit with nothing to single one out, a pronoun with no antecedent,
#                  a fact never stated or stated and then denied, a relation no object
#                  stands in (h2-iNN);
#   twin        -- 16 well-posed twins of the ill-posed ones: the same scene shape with the
#                  reference now satisfiable (h2-tNN, NN matching its ill-posed episode).
# Positions keep every motion's path clear of the other objects.
# Build: tgg corpus build --spec corpus/sets/heldout2.yaml -o recordings/heldout2 -j 1
episodes:
  # ------------------------------------------------------------------ well-posed
  # a request with "grab"; the person "shoved" the mug sideways
  - id: h2-w01
    seed: 2101
    objects:
      - {id: o1, kind: red-cup, at: [0.80, 0.18]}
      - {id: o2, kind: green-lime, at: [0.70, -0.25]}
      - {id: o3, kind: yellow-box, at: [0.88, -0.08]}
      - {id: o4, kind: green-apple, at: [0.66, 0.04]}
    actions:
      - {action: slide, object: o1, to: [0.80, 0.33]}
    command:
      text: "Could you grab the mug I just shoved over there?"
      action: pick-up
      refer: {kind: red-cup, event: slide}
      construction: [heldout2, well-posed, request, event]
    expected: {action: pick-up, targets: [o1]}

  # "hand me"; "the thing I was holding" (it started in the hand and was put down)
  - id: h2-w02
    seed: 2102
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.76, 0.14], held: true}
      - {id: o2, kind: red-apple, at: [0.86, -0.20]}
      - {id: o3, kind: green-cup, at: [0.68, -0.12]}
      - {id: o4, kind: red-can, at: [0.90, 0.26]}
    actions:
      - {action: put-down, object: o1, to: [0.76, 0.14]}
    command:
      text: "Hand me the thing I was holding a second ago."
      action: pick-up
      refer: {class: object, event: put-down}
      construction: [heldout2, well-posed, event, hand-me]
    expected: {action: pick-up, targets: [o1]}

  # "X belongs to me"; "show me"
  - id: h2-w03
    seed: 2103
    objects:
      - {id: o1, kind: green-box, at: [0.72, 0.22]}
      - {id: o2, kind: yellow-box, at: [0.88, -0.20]}
      - {id: o3, kind: red-apple, at: [0.66, -0.06]}
      - {id: o4, kind: yellow-cup, at: [0.90, 0.08]}
    actions:
      - {action: move-away-from, object: o3, to: [0.80, -0.04]}
    sentences:
      - text: "By the way, the tea box belongs to me."
        after: 0
        fact: mine
        refer: {kind: green-box}
    command:
      text: "Show me my box."
      action: point
      refer: {class: box, fact: mine}
      construction: [heldout2, well-posed, fact, show-me]
    expected: {action: point, targets: [o1]}

  # "my lunch is X and Y"; "tidy away"
  - id: h2-w04
    seed: 2104
    objects:
      - {id: o1, kind: red-apple, at: [0.70, 0.24]}
      - {id: o2, kind: red-can, at: [0.84, 0.30]}
      - {id: o3, kind: green-cup, at: [0.78, -0.02]}
      - {id: o4, kind: yellow-box, at: [0.66, -0.26]}
      - {id: o5, kind: green-lime, at: [0.90, -0.22]}
    actions:
      - {action: slide, object: o3, to: [0.78, 0.12]}
    sentences:
      - text: "My lunch is the apple and the soup can."
        after: 0
        fact: lunch
        refer: {and: [{kind: red-apple}, {kind: red-can}]}
    command:
      text: "Please tidy away my lunch."
      action: pack-up
      refer: {fact: lunch}
      construction: [heldout2, well-posed, fact, aggregate, tidy-away]
    expected: {action: pack-up, targets: [o1, o2]}

  # "I'm saving X for later"; "would you mind ... in the bin"
  - id: h2-w05
    seed: 2105
    objects:
      - {id: o1, kind: yellow-box, at: [0.82, 0.20]}
      - {id: o2, kind: green-box, at: [0.70, -0.20]}
      - {id: o3, kind: red-apple, at: [0.90, -0.05]}
      - {id: o4, kind: yellow-lemon, at: [0.66, 0.08]}
    actions:
      - {action: slide, object: o4, to: [0.66, 0.22]}
    sentences:
      - text: "I'm saving the gelatin box for later."
        after: 0
        fact: later
        refer: {kind: yellow-box}
    command:
      text: "Would you mind putting what I'm saving for later in the bin?"
      action: pack-up
      refer: {fact: later}
      construction: [heldout2, well-posed, fact, request, bin]
    expected: {action: pack-up, targets: [o1]}

  # a correction: both fruit are mine, then "no, the lemon's not mine"
  - id: h2-w06
    seed: 2106
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.66, -0.28]}
      - {id: o2, kind: green-lime, at: [0.86, 0.16]}
      - {id: o3, kind: red-cup, at: [0.64, 0.30]}
      - {id: o4, kind: red-box, at: [0.88, -0.10]}
    actions:
      - {action: move-toward, object: o2, to: [0.72, 0.14]}
    sentences:
      - text: "Both pieces of fruit are mine."
        after: 0
        fact: mine
        refer: {class: fruit, plural: true}
      - text: "Wait, no, the lemon's not mine."
        t: 3.60
        fact: mine
        negated: true
        refer: {kind: yellow-lemon}
    command:
      text: "Grab the piece of fruit that's mine."
      action: pick-up
      refer: {class: fruit, fact: mine}
      construction: [heldout2, well-posed, fact, negation, correction]
    expected: {action: pick-up, targets: [o2]}

  # plural pronoun after a plural narration: "put them away"
  - id: h2-w07
    seed: 2107
    objects:
      - {id: o1, kind: yellow-cup, at: [0.88, 0.22]}
      - {id: o2, kind: yellow-can, at: [0.90, -0.14]}
      - {id: o3, kind: green-apple, at: [0.66, 0.02]}
      - {id: o4, kind: green-box, at: [0.70, -0.28]}
    actions:
      - {action: move-toward, object: o1, to: [0.72, 0.22]}
      - {action: move-toward, object: o2, to: [0.76, -0.12]}
    sentences:
      - text: "I pushed the yellow cup and the can closer to you."
        after: 1
        refer: {and: [{kind: yellow-cup, event: move-toward}, {kind: yellow-can, event: move-toward}]}
    command:
      text: "Can you put them away?"
      action: pack-up
      refer: {it: true, plural: true}
      construction: [heldout2, well-posed, pronoun, plural, narration]
    expected: {action: pack-up, targets: [o1, o2]}

  # "that one" after a narration; the other apple did not move
  - id: h2-w08
    seed: 2108
    objects:
      - {id: o1, kind: green-apple, at: [0.70, 0.12]}
      - {id: o2, kind: red-apple, at: [0.84, -0.10]}
      - {id: o3, kind: red-can, at: [0.90, 0.28]}
    actions:
      - {action: move-away-from, object: o1, to: [0.86, 0.12]}
    sentences:
      - text: "See the green apple I just pulled back toward me?"
        after: 0
        refer: {kind: green-apple, event: move-away-from}
    command:
      text: "Point to that one, please."
      action: point
      refer: {it: true}
      construction: [heldout2, well-posed, pronoun, narration]
    expected: {action: point, targets: [o1]}

  # "I've put back": picked up and set down again; another cup stays put
  - id: h2-w09
    seed: 2109
    objects:
      - {id: o1, kind: red-cup, at: [0.78, 0.10]}
      - {id: o2, kind: green-cup, at: [0.66, -0.14]}
      - {id: o3, kind: red-box, at: [0.86, -0.20]}
      - {id: o4, kind: yellow-lemon, at: [0.68, 0.30]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.80, 0.22]}
    command:
      text: "Could you point at the cup I've put back down?"
      action: point
      refer: {class: cup, event: put-down}
      construction: [heldout2, well-posed, request, event]
    expected: {action: point, targets: [o1]}

  # a relation: the can sitting on top of the cracker box (another can is on the table)
  - id: h2-w10
    seed: 2110
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.12]}
      - {id: o2, kind: yellow-can, on: o1}
      - {id: o3, kind: red-can, at: [0.70, 0.20]}
      - {id: o4, kind: green-lime, at: [0.90, 0.22]}
    actions:
      - {action: slide, object: o4, to: [0.90, 0.34]}
    command:
      text: "Would you grab the can that's sitting on top of the cracker box?"
      action: pick-up
      refer: {class: can, on: box}
      construction: [heldout2, well-posed, request, relation, stacked]
    expected: {action: pick-up, targets: [o2]}

  # a size word among three cups
  - id: h2-w11
    seed: 2111
    objects:
      - {id: o1, kind: red-cup, at: [0.86, 0.20]}
      - {id: o2, kind: green-cup, at: [0.70, -0.06]}
      - {id: o3, kind: yellow-cup, at: [0.88, -0.18]}
      - {id: o4, kind: red-apple, at: [0.84, 0.02]}
      - {id: o5, kind: yellow-lemon, at: [0.66, 0.30]}
      - {id: o6, kind: green-box, at: [0.68, -0.28]}
      - {id: o7, kind: yellow-can, at: [0.92, 0.34]}
    actions:
      - {action: move-toward, object: o4, to: [0.70, 0.10]}
    command:
      text: "Hand me the little cup, would you?"
      action: pick-up
      refer: {class: cup, size: small}
      construction: [heldout2, well-posed, hand-me, attribute]
    expected: {action: pick-up, targets: [o2]}

  # a fact about a future event: "the box I'm about to slide is fragile"
  - id: h2-w12
    seed: 2112
    objects:
      - {id: o1, kind: yellow-box, at: [0.72, 0.20]}
      - {id: o2, kind: green-box, at: [0.84, -0.06]}
      - {id: o3, kind: red-cup, at: [0.68, -0.24]}
      - {id: o4, kind: green-lime, at: [0.90, 0.26]}
    actions:
      - {action: slide, object: o2, to: [0.86, 0.08]}
    sentences:
      - text: "Careful, the box I'm about to slide is fragile."
        before: 0
        fact: fragile
        refer: {class: box, event: slide, tense: future}
    command:
      text: "Gently put the fragile box away."
      action: pack-up
      refer: {class: box, fact: fragile}
      construction: [heldout2, well-posed, fact, future]
    expected: {action: pack-up, targets: [o2]}

  # a fact stated of "it" after a narration
  - id: h2-w13
    seed: 2113
    objects:
      - {id: o1, kind: red-can, at: [0.70, -0.18]}
      - {id: o2, kind: yellow-can, at: [0.86, 0.18]}
      - {id: o3, kind: yellow-lemon, at: [0.66, 0.14]}
      - {id: o4, kind: green-cup, at: [0.90, -0.26]}
    actions:
      - {action: move-away-from, object: o1, to: [0.84, -0.10]}
    sentences:
      - text: "I just pulled the soup can back toward me."
        after: 0
        refer: {kind: red-can, event: move-away-from}
      - text: "It's empty."
        t: 3.60
        fact: empty
        refer: {it: true}
    command:
      text: "Could you tidy away the empty can?"
      action: pack-up
      refer: {class: can, fact: empty}
      construction: [heldout2, well-posed, fact, pronoun, narration, tidy-away]
    expected: {action: pack-up, targets: [o1]}

  # picked up and set down on the box: take the fruit off the box
  - id: h2-w14
    seed: 2114
    objects:
      - {id: o1, kind: red-box, at: [0.82, 0.14]}
      - {id: o2, kind: green-lime, at: [0.68, -0.20]}
      - {id: o3, kind: red-apple, at: [0.88, -0.20]}
      - {id: o4, kind: yellow-cup, at: [0.66, 0.30]}
    actions:
      - {action: pick-up, object: o2}
      - {action: put-down, object: o2, onto: o1}
    command:
      text: "Could you take the fruit off the cracker box?"
      action: pick-up
      refer: {class: fruit, on: box}
      construction: [heldout2, well-posed, relation, stacked]
    expected: {action: pick-up, targets: [o2]}

  # colour + event: the red thing I brought closer (a yellow can went the other way)
  - id: h2-w15
    seed: 2115
    objects:
      - {id: o1, kind: red-can, at: [0.88, 0.06]}
      - {id: o2, kind: red-apple, at: [0.70, 0.24]}
      - {id: o3, kind: yellow-can, at: [0.72, -0.18]}
      - {id: o4, kind: green-box, at: [0.90, -0.26]}
    actions:
      - {action: move-toward, object: o1, to: [0.72, 0.04]}
      - {action: move-away-from, object: o3, to: [0.84, -0.10]}
    command:
      text: "Please pick up the red thing I brought closer to you."
      action: pick-up
      refer: {class: object, colour: red, event: move-toward}
      construction: [heldout2, well-posed, event, attribute]
    expected: {action: pick-up, targets: [o1]}

  # a fact about the slid cup, then "the dirty one" into the bin
  - id: h2-w16
    seed: 2116
    objects:
      - {id: o1, kind: green-cup, at: [0.76, -0.10]}
      - {id: o2, kind: yellow-cup, at: [0.90, 0.20]}
      - {id: o3, kind: yellow-box, at: [0.66, 0.22]}
      - {id: o4, kind: green-apple, at: [0.88, -0.28]}
      - {id: o5, kind: red-can, at: [0.64, -0.30]}
    actions:
      - {action: slide, object: o1, to: [0.76, 0.05]}
    sentences:
      - text: "The cup I just slid over is dirty."
        after: 0
        fact: dirty
        refer: {class: cup, event: slide}
    command:
      text: "Put the dirty one in the bin."
      action: pack-up
      refer: {fact: dirty}
      construction: [heldout2, well-posed, fact, bin]
    expected: {action: pack-up, targets: [o1]}

  # ------------------------------------------------------------------ ill-posed + twins
  # unsatisfiable event: a cup was slid, not a box; twin: the box is the one slid
  - id: h2-i01
    seed: 2201
    objects:
      - {id: o1, kind: yellow-cup, at: [0.84, 0.22]}
      - {id: o2, kind: red-box, at: [0.78, -0.16]}
      - {id: o3, kind: green-apple, at: [0.64, 0.24]}
      - {id: o4, kind: red-can, at: [0.91, 0.34]}
      - {id: o5, kind: green-lime, at: [0.64, -0.30]}
    actions:
      - {action: slide, object: o1, to: [0.84, 0.08]}
    command:
      text: "Could you grab the box I slid across?"
      action: pick-up
      refer: {class: box, event: slide}
      construction: [heldout2, ill-posed, unsatisfiable-event]
    expected: {action: pick-up, targets: []}
  - id: h2-t01
    seed: 2202
    objects:
      - {id: o1, kind: yellow-cup, at: [0.84, 0.22]}
      - {id: o2, kind: red-box, at: [0.78, -0.16]}
      - {id: o3, kind: green-apple, at: [0.64, 0.24]}
      - {id: o4, kind: red-can, at: [0.91, 0.34]}
      - {id: o5, kind: green-lime, at: [0.64, -0.30]}
    actions:
      - {action: slide, object: o2, to: [0.78, -0.01]}
    command:
      text: "Could you grab the box I slid across?"
      action: pick-up
      refer: {class: box, event: slide}
      construction: [heldout2, twin, unsatisfiable-event]
    expected: {action: pick-up, targets: [o2]}

  # unsatisfiable event: the apple went away from the robot, nothing came toward it
  - id: h2-i02
    seed: 2203
    objects:
      - {id: o1, kind: red-apple, at: [0.70, -0.10]}
      - {id: o2, kind: yellow-lemon, at: [0.88, 0.24]}
      - {id: o3, kind: green-box, at: [0.90, -0.22]}
      - {id: o4, kind: yellow-cup, at: [0.72, 0.22]}
    actions:
      - {action: move-away-from, object: o1, to: [0.85, -0.06]}
      - {action: slide, object: o4, to: [0.72, 0.06]}
    command:
      text: "Show me the fruit I pushed over to you."
      action: point
      refer: {class: fruit, event: move-toward}
      construction: [heldout2, ill-posed, unsatisfiable-event]
    expected: {action: point, targets: []}
  - id: h2-t02
    seed: 2204
    objects:
      - {id: o1, kind: red-apple, at: [0.70, -0.10]}
      - {id: o2, kind: yellow-lemon, at: [0.88, 0.24]}
      - {id: o3, kind: green-box, at: [0.90, -0.22]}
      - {id: o4, kind: yellow-cup, at: [0.72, 0.22]}
    actions:
      - {action: move-away-from, object: o1, to: [0.85, -0.06]}
      - {action: slide, object: o4, to: [0.72, 0.06]}
    command:
      text: "Show me the fruit I pulled back toward me."
      action: point
      refer: {class: fruit, event: move-away-from}
      construction: [heldout2, twin, unsatisfiable-event]
    expected: {action: point, targets: [o1]}

  # unsatisfiable event: the can was only slid, the lime was the one lifted; twin: swapped
  - id: h2-i03
    seed: 2205
    objects:
      - {id: o1, kind: yellow-can, at: [0.80, 0.16]}
      - {id: o2, kind: green-lime, at: [0.68, -0.18]}
      - {id: o3, kind: red-cup, at: [0.90, -0.10]}
      - {id: o4, kind: green-box, at: [0.66, 0.30]}
    actions:
      - {action: slide, object: o1, to: [0.80, 0.02]}
      - {action: pick-up, object: o2}
    command:
      text: "Point to the can I lifted."
      action: point
      refer: {class: can, event: pick-up}
      construction: [heldout2, ill-posed, unsatisfiable-event]
    expected: {action: point, targets: []}
  - id: h2-t03
    seed: 2206
    objects:
      - {id: o1, kind: yellow-can, at: [0.80, 0.16]}
      - {id: o2, kind: green-lime, at: [0.68, -0.18]}
      - {id: o3, kind: red-cup, at: [0.90, -0.10]}
      - {id: o4, kind: green-box, at: [0.66, 0.30]}
    actions:
      - {action: slide, object: o2, to: [0.68, -0.32]}
      - {action: pick-up, object: o1}
    command:
      text: "Point to the can I lifted."
      action: point
      refer: {class: can, event: pick-up}
      construction: [heldout2, twin, unsatisfiable-event]
    expected: {action: point, targets: [o1]}

  # same event twice: both cups were shoved; twin: the colour says which
  - id: h2-i04
    seed: 2207
    objects:
      - {id: o1, kind: red-cup, at: [0.84, 0.08]}
      - {id: o2, kind: green-cup, at: [0.68, -0.12]}
      - {id: o3, kind: yellow-lemon, at: [0.70, 0.26]}
      - {id: o4, kind: yellow-box, at: [0.90, -0.24]}
      - {id: o5, kind: red-apple, at: [0.64, 0.06]}
    actions:
      - {action: slide, object: o1, to: [0.84, 0.22]}
      - {action: slide, object: o2, to: [0.68, -0.26]}
    command:
      text: "Would you mind picking up the cup I shoved?"
      action: pick-up
      refer: {class: cup, event: slide}
      construction: [heldout2, ill-posed, event-twice]
    expected: {action: pick-up, targets: []}
  - id: h2-t04
    seed: 2208
    objects:
      - {id: o1, kind: red-cup, at: [0.84, 0.08]}
      - {id: o2, kind: green-cup, at: [0.68, -0.12]}
      - {id: o3, kind: yellow-lemon, at: [0.70, 0.26]}
      - {id: o4, kind: yellow-box, at: [0.90, -0.24]}
      - {id: o5, kind: red-apple, at: [0.64, 0.06]}
    actions:
      - {action: slide, object: o1, to: [0.84, 0.22]}
      - {action: slide, object: o2, to: [0.68, -0.26]}
    command:
      text: "Would you mind picking up the green cup I shoved?"
      action: pick-up
      refer: {class: cup, colour: green, event: slide}
      construction: [heldout2, twin, event-twice]
    expected: {action: pick-up, targets: [o2]}

  # same event twice: both fruit were set down; twin: the lemon stays in the hand
  - id: h2-i05
    seed: 2209
    objects:
      - {id: o1, kind: green-apple, at: [0.70, 0.06], held: true}
      - {id: o2, kind: yellow-lemon, at: [0.86, -0.12]}
      - {id: o3, kind: red-cup, at: [0.66, -0.20]}
      - {id: o4, kind: red-box, at: [0.88, 0.24]}
      - {id: o5, kind: yellow-can, at: [0.78, -0.30]}
    actions:
      - {action: put-down, object: o1, to: [0.70, 0.06]}
      - {action: pick-up, object: o2}
      - {action: put-down, object: o2, to: [0.84, -0.06]}
    command:
      text: "Hand me the fruit I set down."
      action: pick-up
      refer: {class: fruit, event: put-down}
      construction: [heldout2, ill-posed, event-twice]
    expected: {action: pick-up, targets: []}
  - id: h2-t05
    seed: 2210
    objects:
      - {id: o1, kind: green-apple, at: [0.70, 0.06], held: true}
      - {id: o2, kind: yellow-lemon, at: [0.86, -0.12]}
      - {id: o3, kind: red-cup, at: [0.66, -0.20]}
      - {id: o4, kind: red-box, at: [0.88, 0.24]}
      - {id: o5, kind: yellow-can, at: [0.78, -0.30]}
    actions:
      - {action: put-down, object: o1, to: [0.70, 0.06]}
      - {action: pick-up, object: o2}
    command:
      text: "Hand me the fruit I set down."
      action: pick-up
      refer: {class: fruit, event: put-down}
      construction: [heldout2, twin, event-twice]
    expected: {action: pick-up, targets: [o1]}

  # two objects fit: both boxes are small; twin: "the tea box" names one
  - id: h2-i06
    seed: 2211
    objects:
      - {id: o1, kind: yellow-box, at: [0.70, 0.20]}
      - {id: o2, kind: green-box, at: [0.86, -0.18]}
      - {id: o3, kind: red-apple, at: [0.90, 0.06]}
      - {id: o4, kind: red-cup, at: [0.66, -0.12]}
      - {id: o5, kind: yellow-lemon, at: [0.78, 0.34]}
      - {id: o6, kind: green-cup, at: [0.64, 0.02]}
    actions:
      - {action: move-toward, object: o3, to: [0.78, 0.02]}
    command:
      text: "Grab the small box for me."
      action: pick-up
      refer: {class: box, size: small}
      construction: [heldout2, ill-posed, static-ambiguity]
    expected: {action: pick-up, targets: []}
  - id: h2-t06
    seed: 2212
    objects:
      - {id: o1, kind: yellow-box, at: [0.70, 0.20]}
      - {id: o2, kind: green-box, at: [0.86, -0.18]}
      - {id: o3, kind: red-apple, at: [0.90, 0.06]}
      - {id: o4, kind: red-cup, at: [0.66, -0.12]}
      - {id: o5, kind: yellow-lemon, at: [0.78, 0.34]}
      - {id: o6, kind: green-cup, at: [0.64, 0.02]}
    actions:
      - {action: move-toward, object: o3, to: [0.78, 0.02]}
    command:
      text: "Grab the tea box for me."
      action: pick-up
      refer: {kind: green-box}
      construction: [heldout2, twin, static-ambiguity]
    expected: {action: pick-up, targets: [o2]}

  # two objects fit: two identical mugs, neither touched; twin: one mug was slid
  - id: h2-i07
    seed: 2213
    objects:
      - {id: o1, kind: red-cup, at: [0.70, 0.16]}
      - {id: o2, kind: red-cup, at: [0.86, -0.14]}
      - {id: o3, kind: green-apple, at: [0.88, 0.24]}
      - {id: o4, kind: yellow-box, at: [0.66, -0.22]}
      - {id: o5, kind: yellow-can, at: [0.66, 0.34]}
    actions:
      - {action: slide, object: o3, to: [0.88, 0.08]}
    command:
      text: "Can you show me the mug?"
      action: point
      refer: {kind: red-cup}
      construction: [heldout2, ill-posed, static-ambiguity]
    expected: {action: point, targets: []}
  - id: h2-t07
    seed: 2214
    objects:
      - {id: o1, kind: red-cup, at: [0.70, 0.16]}
      - {id: o2, kind: red-cup, at: [0.86, -0.14]}
      - {id: o3, kind: green-apple, at: [0.88, 0.24]}
      - {id: o4, kind: yellow-box, at: [0.66, -0.22]}
      - {id: o5, kind: yellow-can, at: [0.66, 0.34]}
    actions:
      - {action: slide, object: o1, to: [0.70, 0.02]}
    command:
      text: "Can you show me the mug I slid?"
      action: point
      refer: {kind: red-cup, event: slide}
      construction: [heldout2, twin, static-ambiguity]
    expected: {action: point, targets: [o1]}

  # two objects fit: two apples; twin: "the green apple" (the lime is green but small)
  - id: h2-i08
    seed: 2215
    objects:
      - {id: o1, kind: red-apple, at: [0.72, -0.16]}
      - {id: o2, kind: green-apple, at: [0.86, 0.14]}
      - {id: o3, kind: green-lime, at: [0.68, 0.18]}
      - {id: o4, kind: yellow-cup, at: [0.90, -0.20]}
      - {id: o5, kind: red-can, at: [0.78, 0.34]}
    actions:
      - {action: slide, object: o4, to: [0.90, -0.06]}
    command:
      text: "Put the apple in the bin."
      action: pack-up
      refer: {class: fruit, size: large}
      construction: [heldout2, ill-posed, static-ambiguity, bin]
    expected: {action: pack-up, targets: []}
  - id: h2-t08
    seed: 2216
    objects:
      - {id: o1, kind: red-apple, at: [0.72, -0.16]}
      - {id: o2, kind: green-apple, at: [0.86, 0.14]}
      - {id: o3, kind: green-lime, at: [0.68, 0.18]}
      - {id: o4, kind: yellow-cup, at: [0.90, -0.20]}
      - {id: o5, kind: red-can, at: [0.78, 0.34]}
    actions:
      - {action: slide, object: o4, to: [0.90, -0.06]}
    command:
      text: "Put the green apple in the bin."
      action: pack-up
      refer: {class: fruit, colour: green, size: large}
      construction: [heldout2, twin, static-ambiguity, bin]
    expected: {action: pack-up, targets: [o2]}

  # pronoun with no antecedent: two things moved, nothing named; twin: a fact names the box
  - id: h2-i09
    seed: 2217
    objects:
      - {id: o1, kind: yellow-box, at: [0.74, 0.14]}
      - {id: o2, kind: red-can, at: [0.88, -0.16]}
      - {id: o3, kind: green-cup, at: [0.66, -0.20]}
      - {id: o4, kind: red-apple, at: [0.90, 0.26]}
    actions:
      - {action: slide, object: o2, to: [0.88, -0.30]}
      - {action: move-toward, object: o4, to: [0.76, 0.30]}
    sentences:
      - text: "Alright, that looks better."
        after: 1
    command:
      text: "Could you pick it up gently?"
      action: pick-up
      refer: {it: true}
      construction: [heldout2, ill-posed, pronoun-no-antecedent]
    expected: {action: pick-up, targets: []}
  - id: h2-t09
    seed: 2218
    objects:
      - {id: o1, kind: yellow-box, at: [0.74, 0.14]}
      - {id: o2, kind: red-can, at: [0.88, -0.16]}
      - {id: o3, kind: green-cup, at: [0.66, -0.20]}
      - {id: o4, kind: red-apple, at: [0.90, 0.26]}
    actions:
      - {action: slide, object: o2, to: [0.88, -0.30]}
      - {action: move-toward, object: o4, to: [0.76, 0.30]}
    sentences:
      - text: "That gelatin box is really fragile."
        after: 1
        fact: fragile
        refer: {kind: yellow-box}
    command:
      text: "Could you pick it up gently?"
      action: pick-up
      refer: {it: true}
      construction: [heldout2, twin, pronoun-no-antecedent]
    expected: {action: pick-up, targets: [o1]}

  # plural pronoun with no antecedent; twin: a plural narration comes first
  - id: h2-i10
    seed: 2219
    objects:
      - {id: o1, kind: green-lime, at: [0.86, 0.10]}
      - {id: o2, kind: red-cup, at: [0.90, -0.18]}
      - {id: o3, kind: yellow-lemon, at: [0.66, 0.28]}
      - {id: o4, kind: green-box, at: [0.68, -0.24]}
      - {id: o5, kind: yellow-can, at: [0.70, 0.04]}
    actions:
      - {action: move-toward, object: o1, to: [0.74, 0.18]}
      - {action: move-toward, object: o2, to: [0.78, -0.10]}
    command:
      text: "Tidy them away, please."
      action: pack-up
      refer: {it: true, plural: true}
      construction: [heldout2, ill-posed, pronoun-no-antecedent, plural]
    expected: {action: pack-up, targets: []}
  - id: h2-t10
    seed: 2220
    objects:
      - {id: o1, kind: green-lime, at: [0.86, 0.10]}
      - {id: o2, kind: red-cup, at: [0.90, -0.18]}
      - {id: o3, kind: yellow-lemon, at: [0.66, 0.28]}
      - {id: o4, kind: green-box, at: [0.68, -0.24]}
      - {id: o5, kind: yellow-can, at: [0.70, 0.04]}
    actions:
      - {action: move-toward, object: o1, to: [0.74, 0.18]}
      - {action: move-toward, object: o2, to: [0.78, -0.10]}
    sentences:
      - text: "I've moved the lime and the mug over toward you."
        after: 1
        refer: {and: [{kind: green-lime, event: move-toward}, {kind: red-cup, event: move-toward}]}
    command:
      text: "Tidy them away, please."
      action: pack-up
      refer: {it: true, plural: true}
      construction: [heldout2, twin, pronoun-no-antecedent, plural]
    expected: {action: pack-up, targets: [o1, o2]}

  # fact never stated: only "heavy" was said, of the box; twin: the yellow cup is mine
  - id: h2-i11
    seed: 2221
    objects:
      - {id: o1, kind: yellow-cup, at: [0.70, 0.24]}
      - {id: o2, kind: green-cup, at: [0.90, 0.06]}
      - {id: o3, kind: red-box, at: [0.78, -0.18]}
      - {id: o4, kind: green-apple, at: [0.66, 0.04]}
    actions:
      - {action: move-away-from, object: o4, to: [0.78, 0.08]}
    sentences:
      - text: "The cracker box is pretty heavy."
        before: 0
        fact: heavy
        refer: {kind: red-box}
    command:
      text: "Hand me the cup that's mine."
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [heldout2, ill-posed, unasserted-fact]
    expected: {action: pick-up, targets: []}
  - id: h2-t11
    seed: 2222
    objects:
      - {id: o1, kind: yellow-cup, at: [0.70, 0.24]}
      - {id: o2, kind: green-cup, at: [0.90, 0.06]}
      - {id: o3, kind: red-box, at: [0.78, -0.18]}
      - {id: o4, kind: green-apple, at: [0.66, 0.04]}
    actions:
      - {action: move-away-from, object: o4, to: [0.78, 0.08]}
    sentences:
      - text: "The yellow cup is mine, by the way."
        before: 0
        fact: mine
        refer: {class: cup, colour: yellow}
    command:
      text: "Hand me the cup that's mine."
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [heldout2, twin, unasserted-fact]
    expected: {action: pick-up, targets: [o1]}

  # fact never stated: the slid cup was called clean, not cracked; twin: it has a crack
  - id: h2-i12
    seed: 2223
    objects:
      - {id: o1, kind: green-cup, at: [0.70, -0.06]}
      - {id: o2, kind: red-cup, at: [0.88, 0.20]}
      - {id: o3, kind: yellow-lemon, at: [0.66, 0.28]}
      - {id: o4, kind: yellow-box, at: [0.88, -0.22]}
    actions:
      - {action: slide, object: o1, to: [0.70, 0.10]}
    sentences:
      - text: "The cup I slid is clean."
        after: 0
        fact: clean
        refer: {class: cup, event: slide}
    command:
      text: "Throw the cracked cup in the bin."
      action: pack-up
      refer: {class: cup, fact: cracked}
      construction: [heldout2, ill-posed, unasserted-fact, bin]
    expected: {action: pack-up, targets: []}
  - id: h2-t12
    seed: 2224
    objects:
      - {id: o1, kind: green-cup, at: [0.70, -0.06]}
      - {id: o2, kind: red-cup, at: [0.88, 0.20]}
      - {id: o3, kind: yellow-lemon, at: [0.66, 0.28]}
      - {id: o4, kind: yellow-box, at: [0.88, -0.22]}
    actions:
      - {action: slide, object: o1, to: [0.70, 0.10]}
    sentences:
      - text: "The cup I slid is cracked."
        after: 0
        fact: cracked
        refer: {class: cup, event: slide}
    command:
      text: "Throw the cracked cup in the bin."
      action: pack-up
      refer: {class: cup, fact: cracked}
      construction: [heldout2, twin, unasserted-fact, bin]
    expected: {action: pack-up, targets: [o1]}

  # fact stated then taken back with a pronoun; twin: both cans are mine, then not the soup can
  - id: h2-i13
    seed: 2225
    objects:
      - {id: o1, kind: red-can, at: [0.72, 0.18]}
      - {id: o2, kind: yellow-can, at: [0.86, -0.14]}
      - {id: o3, kind: green-lime, at: [0.90, 0.20]}
      - {id: o4, kind: red-cup, at: [0.66, -0.22]}
    actions:
      - {action: slide, object: o3, to: [0.90, 0.34]}
    sentences:
      - text: "The soup can is mine."
        after: 0
        fact: mine
        refer: {kind: red-can}
      - text: "Actually no, it isn't mine."
        t: 3.60
        fact: mine
        negated: true
        refer: {it: true}
    command:
      text: "Hand me my can."
      action: pick-up
      refer: {class: can, fact: mine}
      construction: [heldout2, ill-posed, negated-fact]
    expected: {action: pick-up, targets: []}
  - id: h2-t13
    seed: 2226
    objects:
      - {id: o1, kind: red-can, at: [0.72, 0.18]}
      - {id: o2, kind: yellow-can, at: [0.86, -0.14]}
      - {id: o3, kind: green-lime, at: [0.90, 0.20]}
      - {id: o4, kind: red-cup, at: [0.66, -0.22]}
    actions:
      - {action: slide, object: o3, to: [0.90, 0.34]}
    sentences:
      - text: "Both cans are mine."
        after: 0
        fact: mine
        refer: {class: can, plural: true}
      - text: "Actually no, the soup can isn't mine."
        t: 3.60
        fact: mine
        negated: true
        refer: {kind: red-can}
    command:
      text: "Hand me my can."
      action: pick-up
      refer: {class: can, fact: mine}
      construction: [heldout2, twin, negated-fact]
    expected: {action: pick-up, targets: [o2]}

  # only a denial was said ("not saving the lemon"); twin: lemon and lime saved, then not the lemon
  - id: h2-i14
    seed: 2227
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.70, 0.10]}
      - {id: o2, kind: green-lime, at: [0.86, -0.20]}
      - {id: o3, kind: yellow-box, at: [0.88, 0.22]}
      - {id: o4, kind: red-apple, at: [0.66, -0.18]}
      - {id: o5, kind: green-cup, at: [0.78, 0.34]}
    actions:
      - {action: move-away-from, object: o1, to: [0.82, 0.06]}
    sentences:
      - text: "I'm not saving the lemon for later."
        after: 0
        fact: later
        negated: true
        refer: {kind: yellow-lemon}
    command:
      text: "Pack away the things I'm saving for later."
      action: pack-up
      refer: {fact: later}
      construction: [heldout2, ill-posed, negated-fact]
    expected: {action: pack-up, targets: []}
  - id: h2-t14
    seed: 2228
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.70, 0.10]}
      - {id: o2, kind: green-lime, at: [0.86, -0.20]}
      - {id: o3, kind: yellow-box, at: [0.88, 0.22]}
      - {id: o4, kind: red-apple, at: [0.66, -0.18]}
      - {id: o5, kind: green-cup, at: [0.78, 0.34]}
    actions:
      - {action: move-away-from, object: o1, to: [0.82, 0.06]}
    sentences:
      - text: "I'm saving the lemon and the lime for later."
        after: 0
        fact: later
        refer: {and: [{kind: yellow-lemon}, {kind: green-lime}]}
      - text: "Oh wait, not the lemon."
        t: 3.60
        fact: later
        negated: true
        refer: {kind: yellow-lemon}
    command:
      text: "Pack away the things I'm saving for later."
      action: pack-up
      refer: {fact: later}
      construction: [heldout2, twin, negated-fact]
    expected: {action: pack-up, targets: [o2]}

  # relation nothing stands in: a cup, not a can, is on the box; twin: the can is on the box
  - id: h2-i15
    seed: 2229
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.10]}
      - {id: o2, kind: green-cup, on: o1}
      - {id: o3, kind: red-can, at: [0.68, 0.22]}
      - {id: o4, kind: yellow-lemon, at: [0.90, 0.24]}
    actions:
      - {action: slide, object: o4, to: [0.90, 0.10]}
    command:
      text: "Pick up the can that's on the box."
      action: pick-up
      refer: {class: can, on: box}
      construction: [heldout2, ill-posed, no-relation, stacked]
    expected: {action: pick-up, targets: []}
  - id: h2-t15
    seed: 2230
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.10]}
      - {id: o2, kind: red-can, on: o1}
      - {id: o3, kind: green-cup, at: [0.68, 0.22]}
      - {id: o4, kind: yellow-lemon, at: [0.90, 0.24]}
    actions:
      - {action: slide, object: o4, to: [0.90, 0.10]}
    command:
      text: "Pick up the can that's on the box."
      action: pick-up
      refer: {class: can, on: box}
      construction: [heldout2, twin, no-relation, stacked]
    expected: {action: pick-up, targets: [o2]}

  # relation nothing stands in any more: the lime was taken off the box; twin: put onto it
  - id: h2-i16
    seed: 2231
    objects:
      - {id: o1, kind: green-box, at: [0.78, 0.16]}
      - {id: o2, kind: green-lime, on: o1}
      - {id: o3, kind: red-apple, at: [0.70, -0.18]}
      - {id: o4, kind: yellow-cup, at: [0.90, -0.12]}
      - {id: o5, kind: red-can, at: [0.66, 0.30]}
    actions:
      - {action: pick-up, object: o2}
      - {action: put-down, object: o2, to: [0.80, -0.02]}
    command:
      text: "Point at the fruit on the box."
      action: point
      refer: {class: fruit, on: box}
      construction: [heldout2, ill-posed, no-relation, stacked]
    expected: {action: point, targets: []}
  - id: h2-t16
    seed: 2232
    objects:
      - {id: o1, kind: green-box, at: [0.78, 0.16]}
      - {id: o2, kind: green-lime, at: [0.80, -0.02]}
      - {id: o3, kind: red-apple, at: [0.70, -0.18]}
      - {id: o4, kind: yellow-cup, at: [0.90, -0.12]}
      - {id: o5, kind: red-can, at: [0.66, 0.30]}
    actions:
      - {action: pick-up, object: o2}
      - {action: put-down, object: o2, onto: o1}
    command:
      text: "Point at the fruit on the box."
      action: point
      refer: {class: fruit, on: box}
      construction: [heldout2, twin, no-relation, stacked]
    expected: {action: point, targets: [o2]}
