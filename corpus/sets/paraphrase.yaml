# Paraphrase evaluation set: the whole pipeline on NATURAL PHRASING.  Every command and
# every statement is copied verbatim from a row of tests/data/paraphrases.tsv (mood
# imperative / declarative); the scenes are built so that each command has exactly one
# right answer (or a right plural answer), resolved from the simulation by `refer`.
# Categories (construction: [paraphrase, <category>]): robot-verbs, requests,
# person-events (commands about what the person did), statements (statement(s) then a
# command looking the fact up: facts, partial, inverted, negated statements), pronouns
# (narration or statement, then a pronoun command), noun-phrases, fillers.
# Word senses used (the table's lexicon): mug / glass / cup = any cup, tin / can = any can,
# crate / box = any box, "the mug" etc. without a modifier only where the scene has one cup;
# soup can = red-can, cracker box = red-box, lemon / lime / apple = that fruit.
# DIRECTION CONVENTION: the person stands at the far side (+x) and says "me" of
# themself, so "closer to me" / "towards me" / "pull" = toward the person = tgg
# `move-away-from` (+x, away from the robot), and "away from me" / "further from me" /
# "pushed away" = tgg `move-toward` (-x, toward the robot/camera).  "to the left" /
# "to the right" are the person's: their left is the robot's right (-y).
# Rows naming fruit the catalogue lacks (pear, banana, orange, peach), objects it lacks
# (green can, big yellow box, big green box, small red mug), superlatives, spatial
# relations, "other", negated events and future/present-tense commands are not used:
# the spec format (or the catalogue) cannot express them.
# Generated positions keep every motion's path clear of the other objects.
# Build: tgg corpus build --spec corpus/sets/paraphrase.yaml -o recordings/paraphrase -j 1
episodes:
  # ---- robot-verbs ----
  - id: para-001
    seed: 3001
    light: 0.97
    objects:
      - {id: o1, kind: red-cup, at: [0.85, -0.27]}
      - {id: o2, kind: green-cup, at: [0.66, -0.04]}
      - {id: o3, kind: yellow-lemon, at: [0.88, 0.01]}
      - {id: o4, kind: red-box, at: [0.82, 0.28]}
    actions:
      - {action: slide, object: o2, to: [0.67, 0.12]}
    command:
      text: "Lift the red cup."
      action: pick-up
      refer: {class: cup, colour: red}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-002
    seed: 3002
    light: 1.09
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.76, 0.19]}
      - {id: o2, kind: green-lime, at: [0.87, -0.14]}
      - {id: o3, kind: red-apple, at: [0.79, -0.30]}
      - {id: o4, kind: yellow-cup, at: [0.76, -0.01]}
    actions:
      - {action: move-toward, object: o3, to: [0.64, -0.30]}
    command:
      text: "Grab the lemon."
      action: pick-up
      refer: {kind: yellow-lemon}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-003
    seed: 3003
    light: 0.88
    objects:
      - {id: o1, kind: red-box, at: [0.76, 0.04]}
      - {id: o2, kind: yellow-box, at: [0.73, -0.30]}
      - {id: o3, kind: green-cup, at: [0.90, 0.23]}
      - {id: o4, kind: red-can, at: [0.78, 0.31]}
    actions:
      - {action: move-toward, object: o4, to: [0.63, 0.31]}
    command:
      text: "Give me the small box."
      action: pick-up
      refer: {class: box, size: small}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o2]}
  - id: para-004
    seed: 3004
    light: 1.00
    objects:
      - {id: o1, kind: green-cup, at: [0.68, -0.18]}
      - {id: o2, kind: red-cup, at: [0.78, -0.06]}
      - {id: o3, kind: yellow-cup, at: [0.72, 0.14]}
      - {id: o4, kind: green-lime, at: [0.85, 0.31]}
    actions:
      - {action: move-away-from, object: o2, to: [0.92, -0.05]}
    command:
      text: "Hand me the green mug."
      action: pick-up
      refer: {class: cup, colour: green}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-005
    seed: 3005
    light: 1.12
    objects:
      - {id: o1, kind: red-can, at: [0.81, 0.06]}
      - {id: o2, kind: yellow-can, at: [0.77, 0.21]}
      - {id: o3, kind: red-apple, at: [0.81, -0.17]}
      - {id: o4, kind: yellow-box, at: [0.67, -0.26]}
    actions:
      - {action: move-toward, object: o2, to: [0.62, 0.21]}
    command:
      text: "Pass me the soup can."
      action: pick-up
      refer: {kind: red-can}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-006
    seed: 3006
    light: 0.91
    objects:
      - {id: o1, kind: red-box, at: [0.87, -0.00]}
      - {id: o2, kind: green-box, at: [0.84, 0.26]}
      - {id: o3, kind: yellow-lemon, at: [0.64, 0.08]}
      - {id: o4, kind: green-cup, at: [0.71, -0.19]}
    actions:
      - {action: slide, object: o3, to: [0.65, -0.06]}
    command:
      text: "Pick up the big crate."
      action: pick-up
      refer: {class: box, size: large}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-007
    seed: 3007
    light: 1.03
    objects:
      - {id: o1, kind: green-lime, at: [0.90, 0.09]}
      - {id: o2, kind: green-apple, at: [0.77, -0.17]}
      - {id: o3, kind: yellow-lemon, at: [0.65, -0.04]}
      - {id: o4, kind: red-cup, at: [0.88, 0.25]}
    actions:
      - {action: move-toward, object: o4, to: [0.74, 0.26]}
    command:
      text: "Fetch me the lime."
      action: pick-up
      refer: {kind: green-lime}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-008
    seed: 3008
    light: 1.15
    objects:
      - {id: o1, kind: yellow-can, at: [0.85, 0.25]}
      - {id: o2, kind: red-apple, at: [0.70, -0.14]}
      - {id: o3, kind: green-cup, at: [0.68, 0.28]}
      - {id: o4, kind: yellow-box, at: [0.82, 0.01]}
    actions:
      - {action: slide, object: o3, to: [0.68, 0.13]}
    command:
      text: "Bring me the tin."
      action: pick-up
      refer: {class: can}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-009
    seed: 3009
    light: 0.94
    objects:
      - {id: o1, kind: red-box, at: [0.81, -0.03]}
      - {id: o2, kind: yellow-box, at: [0.66, 0.24]}
      - {id: o3, kind: red-apple, at: [0.87, 0.28]}
      - {id: o4, kind: green-lime, at: [0.79, -0.30]}
    actions:
      - {action: move-away-from, object: o4, to: [0.93, -0.30]}
    command:
      text: "Raise the cracker box."
      action: pick-up
      refer: {kind: red-box}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-010
    seed: 3010
    light: 1.06
    objects:
      - {id: o1, kind: green-cup, at: [0.65, 0.17]}
      - {id: o2, kind: red-cup, at: [0.83, -0.12]}
      - {id: o3, kind: yellow-can, at: [0.66, -0.19]}
      - {id: o4, kind: yellow-lemon, at: [0.83, 0.31]}
    actions:
      - {action: slide, object: o2, to: [0.82, 0.02]}
    command:
      text: "Hold up the little mug."
      action: pick-up
      refer: {class: cup, size: small}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-011
    seed: 3011
    light: 0.85
    objects:
      - {id: o1, kind: yellow-can, at: [0.74, 0.10]}
      - {id: o2, kind: red-can, at: [0.84, -0.18]}
      - {id: o3, kind: green-box, at: [0.67, -0.18]}
      - {id: o4, kind: red-apple, at: [0.87, 0.30]}
    actions:
      - {action: move-toward, object: o4, to: [0.73, 0.30]}
    command:
      text: "Lift up the large can."
      action: pick-up
      refer: {class: can, size: large}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-012
    seed: 3012
    light: 0.97
    objects:
      - {id: o1, kind: yellow-box, at: [0.68, 0.11]}
      - {id: o2, kind: green-box, at: [0.89, 0.20]}
      - {id: o3, kind: yellow-cup, at: [0.66, -0.28]}
      - {id: o4, kind: yellow-lemon, at: [0.72, 0.31]}
    actions:
      - {action: slide, object: o2, to: [0.89, 0.06]}
    command:
      text: "Give me the yellow box."
      action: pick-up
      refer: {class: box, colour: yellow}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-013
    seed: 3013
    light: 1.09
    objects:
      - {id: o1, kind: red-can, at: [0.70, 0.09]}
      - {id: o2, kind: yellow-can, at: [0.69, -0.06]}
      - {id: o3, kind: red-cup, at: [0.67, -0.31]}
      - {id: o4, kind: green-lime, at: [0.91, -0.21]}
    actions:
      - {action: move-away-from, object: o2, to: [0.83, -0.06]}
    command:
      text: "Pass the red tin to me."
      action: pick-up
      refer: {class: can, colour: red}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-014
    seed: 3014
    light: 0.88
    objects:
      - {id: o1, kind: yellow-cup, at: [0.67, 0.14]}
      - {id: o2, kind: green-cup, at: [0.82, -0.02]}
      - {id: o3, kind: red-box, at: [0.68, -0.26]}
      - {id: o4, kind: yellow-lemon, at: [0.81, 0.27]}
    actions:
      - {action: slide, object: o4, to: [0.82, 0.12]}
    command:
      text: "Get the big glass for me."
      action: pick-up
      refer: {class: cup, size: large}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-015
    seed: 3015
    light: 1.00
    objects:
      - {id: o1, kind: red-can, at: [0.70, 0.14]}
      - {id: o2, kind: yellow-can, at: [0.84, 0.04]}
      - {id: o3, kind: green-apple, at: [0.85, -0.19]}
      - {id: o4, kind: green-cup, at: [0.68, 0.31]}
    actions:
      - {action: pick-up, object: o3}
    command:
      text: "Hand me the tiny can."
      action: pick-up
      refer: {class: can, size: small}
      construction: [paraphrase, robot-verbs]
    expected: {action: pick-up, targets: [o1]}
  - id: para-016
    seed: 3016
    light: 1.12
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.66, -0.18]}
      - {id: o2, kind: red-apple, at: [0.68, 0.06]}
      - {id: o3, kind: green-lime, at: [0.85, 0.16]}
      - {id: o4, kind: red-can, at: [0.67, 0.23]}
    actions:
      - {action: slide, object: o3, to: [0.84, 0.00]}
    command:
      text: "Point at the lemon."
      action: point
      refer: {kind: yellow-lemon}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-017
    seed: 3017
    light: 0.91
    objects:
      - {id: o1, kind: red-cup, at: [0.71, 0.01]}
      - {id: o2, kind: yellow-cup, at: [0.85, -0.30]}
      - {id: o3, kind: green-box, at: [0.81, 0.18]}
      - {id: o4, kind: green-apple, at: [0.86, -0.12]}
    actions:
      - {action: move-toward, object: o2, to: [0.70, -0.29]}
    command:
      text: "Point to the red mug."
      action: point
      refer: {class: cup, colour: red}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-018
    seed: 3018
    light: 1.03
    objects:
      - {id: o1, kind: red-box, at: [0.72, 0.04]}
      - {id: o2, kind: green-box, at: [0.77, -0.24]}
      - {id: o3, kind: yellow-can, at: [0.81, 0.29]}
      - {id: o4, kind: green-lime, at: [0.91, -0.11]}
    actions:
      - {action: move-toward, object: o3, to: [0.68, 0.29]}
    command:
      text: "Show me the cracker box."
      action: point
      refer: {kind: red-box}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-019
    seed: 3019
    light: 1.15
    objects:
      - {id: o1, kind: red-can, at: [0.84, 0.02]}
      - {id: o2, kind: yellow-can, at: [0.71, -0.26]}
      - {id: o3, kind: yellow-lemon, at: [0.76, 0.22]}
      - {id: o4, kind: red-cup, at: [0.68, 0.04]}
    actions:
      - {action: move-away-from, object: o3, to: [0.91, 0.21]}
    command:
      text: "Indicate the small can."
      action: point
      refer: {class: can, size: small}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-020
    seed: 3020
    light: 0.94
    objects:
      - {id: o1, kind: green-cup, at: [0.89, 0.29]}
      - {id: o2, kind: yellow-cup, at: [0.74, 0.07]}
      - {id: o3, kind: green-apple, at: [0.89, -0.07]}
      - {id: o4, kind: red-box, at: [0.70, -0.21]}
    actions:
      - {action: slide, object: o3, to: [0.89, 0.07]}
    command:
      text: "Point out the green glass."
      action: point
      refer: {class: cup, colour: green}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-021
    seed: 3021
    light: 1.06
    objects:
      - {id: o1, kind: yellow-box, at: [0.72, 0.14]}
      - {id: o2, kind: red-box, at: [0.69, -0.26]}
      - {id: o3, kind: yellow-lemon, at: [0.90, -0.00]}
      - {id: o4, kind: green-cup, at: [0.83, 0.31]}
    actions:
      - {action: move-toward, object: o4, to: [0.68, 0.30]}
    command:
      text: "Gesture towards the yellow box."
      action: point
      refer: {class: box, colour: yellow}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-022
    seed: 3022
    light: 0.85
    objects:
      - {id: o1, kind: green-lime, at: [0.89, -0.12]}
      - {id: o2, kind: yellow-lemon, at: [0.73, -0.05]}
      - {id: o3, kind: green-apple, at: [0.73, 0.26]}
      - {id: o4, kind: yellow-box, at: [0.69, -0.23]}
    actions:
      - {action: slide, object: o2, to: [0.72, 0.10]}
    command:
      text: "Show me which one is the lime."
      action: point
      refer: {kind: green-lime}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-023
    seed: 3023
    light: 0.97
    objects:
      - {id: o1, kind: red-cup, at: [0.82, -0.15]}
      - {id: o2, kind: green-cup, at: [0.72, -0.02]}
      - {id: o3, kind: red-can, at: [0.77, 0.12]}
      - {id: o4, kind: green-box, at: [0.68, 0.28]}
    actions:
      - {action: move-toward, object: o3, to: [0.63, 0.12]}
    command:
      text: "Point towards the large mug."
      action: point
      refer: {class: cup, size: large}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o1]}
  - id: para-024
    seed: 3024
    light: 1.09
    objects:
      - {id: o1, kind: red-cup, at: [0.87, 0.27]}
      - {id: o2, kind: green-cup, at: [0.80, 0.12]}
      - {id: o3, kind: yellow-box, at: [0.73, -0.10]}
      - {id: o4, kind: red-apple, at: [0.66, -0.26]}
    actions:
      - {action: move-away-from, object: o4, to: [0.79, -0.26]}
    command:
      text: "Pack up the red cup."
      action: pack-up
      refer: {class: cup, colour: red}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1]}
  - id: para-025
    seed: 3025
    light: 0.88
    objects:
      - {id: o1, kind: red-box, at: [0.82, 0.29]}
      - {id: o2, kind: yellow-box, at: [0.67, -0.27]}
      - {id: o3, kind: green-lime, at: [0.72, 0.05]}
      - {id: o4, kind: yellow-cup, at: [0.90, -0.22]}
    actions:
      - {action: slide, object: o4, to: [0.90, -0.07]}
    command:
      text: "Put away the cracker box."
      action: pack-up
      refer: {kind: red-box}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1]}
  - id: para-026
    seed: 3026
    light: 1.00
    objects:
      - {id: o1, kind: red-can, at: [0.83, -0.27]}
      - {id: o2, kind: yellow-can, at: [0.69, -0.03]}
      - {id: o3, kind: green-apple, at: [0.87, 0.08]}
      - {id: o4, kind: red-cup, at: [0.65, -0.29]}
    actions:
      - {action: slide, object: o3, to: [0.88, -0.07]}
    command:
      text: "Tidy up the cans."
      action: pack-up
      refer: {class: can, plural: true}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-027
    seed: 3027
    light: 1.12
    objects:
      - {id: o1, kind: red-cup, at: [0.68, 0.05]}
      - {id: o2, kind: yellow-cup, at: [0.84, -0.28]}
      - {id: o3, kind: yellow-lemon, at: [0.90, 0.25]}
      - {id: o4, kind: green-box, at: [0.89, -0.04]}
    actions:
      - {action: move-toward, object: o3, to: [0.76, 0.25]}
    command:
      text: "Clear away the mugs."
      action: pack-up
      refer: {class: cup, plural: true}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-028
    seed: 3028
    light: 0.91
    objects:
      - {id: o1, kind: green-lime, at: [0.73, -0.09]}
      - {id: o2, kind: red-apple, at: [0.90, -0.20]}
      - {id: o3, kind: yellow-cup, at: [0.75, 0.24]}
      - {id: o4, kind: yellow-can, at: [0.72, -0.29]}
    actions:
      - {action: slide, object: o3, to: [0.75, 0.09]}
    command:
      text: "Throw away the lime."
      action: pack-up
      refer: {kind: green-lime}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1]}
  - id: para-029
    seed: 3029
    light: 1.03
    objects:
      - {id: o1, kind: yellow-box, at: [0.67, 0.01]}
      - {id: o2, kind: green-box, at: [0.88, -0.23]}
      - {id: o3, kind: red-cup, at: [0.85, 0.09]}
      - {id: o4, kind: red-apple, at: [0.72, 0.26]}
    actions:
      - {action: move-away-from, object: o4, to: [0.88, 0.26]}
    command:
      text: "Clear up the small boxes."
      action: pack-up
      refer: {class: box, size: small, plural: true}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-030
    seed: 3030
    light: 1.15
    objects:
      - {id: o1, kind: red-apple, at: [0.80, -0.07]}
      - {id: o2, kind: green-apple, at: [0.88, -0.26]}
      - {id: o3, kind: green-lime, at: [0.79, 0.23]}
      - {id: o4, kind: red-cup, at: [0.71, -0.25]}
    actions:
      - {action: slide, object: o3, to: [0.79, 0.10]}
    command:
      text: "Tidy away the apples."
      action: pack-up
      refer: {and: [{kind: red-apple}, {kind: green-apple}]}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-031
    seed: 3031
    light: 0.94
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.84, 0.27]}
      - {id: o2, kind: green-apple, at: [0.84, -0.08]}
      - {id: o3, kind: red-can, at: [0.67, -0.12]}
      - {id: o4, kind: green-cup, at: [0.66, 0.07]}
    actions:
      - {action: pick-up, object: o2}
      - {action: put-down, object: o2, to: [0.84, -0.08]}
    command:
      text: "Toss the lemon in the bin."
      action: pack-up
      refer: {kind: yellow-lemon}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1]}
  - id: para-032
    seed: 3032
    light: 1.06
    objects:
      - {id: o1, kind: green-cup, at: [0.85, 0.17]}
      - {id: o2, kind: red-cup, at: [0.71, 0.01]}
      - {id: o3, kind: yellow-box, at: [0.87, -0.20]}
      - {id: o4, kind: yellow-lemon, at: [0.69, 0.21]}
    actions:
      - {action: slide, object: o2, to: [0.71, -0.13]}
    command:
      text: "Remove the green cup from the table."
      action: pack-up
      refer: {class: cup, colour: green, on: table}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1]}
  - id: para-033
    seed: 3033
    light: 0.85
    objects:
      - {id: o1, kind: yellow-box, at: [0.69, 0.02]}
      - {id: o2, kind: red-can, on: o1}
      - {id: o3, kind: yellow-can, at: [0.71, -0.30]}
      - {id: o4, kind: green-lime, at: [0.79, -0.15]}
    actions:
      - {action: move-toward, object: o4, to: [0.65, -0.15]}
    command:
      text: "Point at the tin that's resting on top of the small yellow crate."
      action: point
      refer: {class: can, on: box}
      construction: [paraphrase, robot-verbs]
    expected: {action: point, targets: [o2]}
  - id: para-034
    seed: 3034
    light: 0.97
    objects:
      - {id: o1, kind: red-can, at: [0.76, -0.01]}
      - {id: o2, kind: yellow-can, at: [0.81, -0.30]}
      - {id: o3, kind: green-lime, at: [0.66, -0.27]}
      - {id: o4, kind: yellow-box, at: [0.81, 0.19]}
    actions:
      - {action: slide, object: o3, to: [0.66, -0.13]}
    command:
      text: "Put the soup can in the bin."
      action: pack-up
      refer: {kind: red-can}
      construction: [paraphrase, robot-verbs]
    expected: {action: pack-up, targets: [o1]}
  # ---- requests ----
  - id: para-035
    seed: 3035
    light: 1.09
    objects:
      - {id: o1, kind: red-cup, at: [0.88, 0.09]}
      - {id: o2, kind: yellow-lemon, at: [0.74, -0.21]}
      - {id: o3, kind: red-box, at: [0.72, 0.29]}
      - {id: o4, kind: green-apple, at: [0.88, -0.12]}
    actions:
      - {action: slide, object: o2, to: [0.74, -0.06]}
    command:
      text: "Can you pick the mug up?"
      action: pick-up
      refer: {class: cup}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-036
    seed: 3036
    light: 0.88
    objects:
      - {id: o1, kind: green-box, at: [0.76, 0.14]}
      - {id: o2, kind: red-apple, at: [0.82, -0.07]}
      - {id: o3, kind: yellow-cup, at: [0.66, -0.24]}
      - {id: o4, kind: green-lime, at: [0.84, 0.27]}
    actions:
      - {action: move-toward, object: o2, to: [0.66, -0.07]}
    command:
      text: "Could you pack the box away, please?"
      action: pack-up
      refer: {class: box}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1]}
  - id: para-037
    seed: 3037
    light: 1.00
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.75, -0.18]}
      - {id: o2, kind: green-lime, at: [0.91, 0.20]}
      - {id: o3, kind: red-cup, at: [0.72, 0.23]}
      - {id: o4, kind: yellow-box, at: [0.88, -0.30]}
    actions:
      - {action: slide, object: o3, to: [0.72, 0.10]}
    command:
      text: "Would you hand me the lemon?"
      action: pick-up
      refer: {kind: yellow-lemon}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-038
    seed: 3038
    light: 1.12
    objects:
      - {id: o1, kind: red-cup, at: [0.65, 0.09]}
      - {id: o2, kind: green-cup, at: [0.75, 0.27]}
      - {id: o3, kind: yellow-can, at: [0.74, -0.16]}
      - {id: o4, kind: red-apple, at: [0.89, 0.01]}
    actions:
      - {action: move-away-from, object: o3, to: [0.89, -0.15]}
    command:
      text: "Robot, grab the red cup."
      action: pick-up
      refer: {class: cup, colour: red}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-039
    seed: 3039
    light: 0.91
    objects:
      - {id: o1, kind: yellow-box, at: [0.86, -0.21]}
      - {id: o2, kind: red-can, at: [0.79, -0.01]}
      - {id: o3, kind: green-cup, at: [0.66, -0.31]}
      - {id: o4, kind: yellow-lemon, at: [0.85, 0.17]}
    actions:
      - {action: move-toward, object: o2, to: [0.64, -0.02]}
    command:
      text: "Okay, now put the crate away."
      action: pack-up
      refer: {class: box}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1]}
  - id: para-040
    seed: 3040
    light: 1.03
    objects:
      - {id: o1, kind: red-apple, at: [0.80, 0.06]}
      - {id: o2, kind: green-lime, at: [0.67, 0.26]}
      - {id: o3, kind: yellow-cup, at: [0.72, -0.28]}
      - {id: o4, kind: green-box, at: [0.68, -0.07]}
    actions:
      - {action: slide, object: o2, to: [0.67, 0.12]}
    command:
      text: "So, pick the apple up."
      action: pick-up
      refer: {kind: red-apple}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-041
    seed: 3041
    light: 1.15
    objects:
      - {id: o1, kind: red-can, at: [0.75, 0.17]}
      - {id: o2, kind: yellow-can, at: [0.87, -0.31]}
      - {id: o3, kind: green-cup, at: [0.81, -0.12]}
      - {id: o4, kind: yellow-lemon, at: [0.90, 0.00]}
    actions:
      - {action: move-toward, object: o3, to: [0.66, -0.11]}
    command:
      text: "Now tidy the cans up."
      action: pack-up
      refer: {class: can, plural: true}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-042
    seed: 3042
    light: 0.94
    objects:
      - {id: o1, kind: green-cup, at: [0.73, -0.27]}
      - {id: o2, kind: yellow-cup, at: [0.69, -0.08]}
      - {id: o3, kind: red-box, at: [0.82, 0.24]}
      - {id: o4, kind: red-apple, at: [0.90, -0.16]}
    actions:
      - {action: slide, object: o4, to: [0.90, -0.01]}
    command:
      text: "Please lift the small glass."
      action: pick-up
      refer: {class: cup, size: small}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-043
    seed: 3043
    light: 1.06
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.07]}
      - {id: o2, kind: yellow-box, at: [0.87, 0.29]}
      - {id: o3, kind: green-lime, at: [0.75, -0.30]}
      - {id: o4, kind: red-can, at: [0.65, 0.13]}
    actions:
      - {action: move-away-from, object: o3, to: [0.90, -0.30]}
    command:
      text: "Can you show me the cracker box?"
      action: point
      refer: {kind: red-box}
      construction: [paraphrase, requests]
    expected: {action: point, targets: [o1]}
  - id: para-044
    seed: 3044
    light: 0.85
    objects:
      - {id: o1, kind: yellow-cup, at: [0.67, 0.29]}
      - {id: o2, kind: red-cup, at: [0.66, 0.08]}
      - {id: o3, kind: yellow-lemon, at: [0.88, -0.27]}
      - {id: o4, kind: green-box, at: [0.69, -0.29]}
    actions:
      - {action: slide, object: o3, to: [0.88, -0.12]}
    command:
      text: "Could you point to the yellow mug for me?"
      action: point
      refer: {class: cup, colour: yellow}
      construction: [paraphrase, requests]
    expected: {action: point, targets: [o1]}
  - id: para-045
    seed: 3045
    light: 0.97
    objects:
      - {id: o1, kind: green-cup, at: [0.67, -0.14]}
      - {id: o2, kind: yellow-cup, at: [0.86, -0.14]}
      - {id: o3, kind: red-can, at: [0.81, 0.24]}
      - {id: o4, kind: red-apple, at: [0.79, 0.02]}
    actions:
      - {action: move-toward, object: o3, to: [0.65, 0.25]}
    command:
      text: "I want you to clear the glasses away."
      action: pack-up
      refer: {class: cup, plural: true}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-046
    seed: 3046
    light: 1.09
    objects:
      - {id: o1, kind: red-can, at: [0.83, 0.23]}
      - {id: o2, kind: yellow-can, at: [0.81, -0.06]}
      - {id: o3, kind: green-apple, at: [0.80, -0.21]}
      - {id: o4, kind: yellow-box, at: [0.67, 0.26]}
    actions:
      - {action: move-toward, object: o3, to: [0.66, -0.21]}
    command:
      text: "Please put the soup can away."
      action: pack-up
      refer: {kind: red-can}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1]}
  - id: para-047
    seed: 3047
    light: 0.88
    objects:
      - {id: o1, kind: red-box, at: [0.76, 0.19]}
      - {id: o2, kind: green-box, at: [0.84, -0.10]}
      - {id: o3, kind: yellow-cup, at: [0.65, -0.31]}
      - {id: o4, kind: green-lime, at: [0.85, -0.27]}
    actions:
      - {action: slide, object: o3, to: [0.66, -0.17]}
    command:
      text: "Would you be able to lift the big box?"
      action: pick-up
      refer: {class: box, size: large}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-048
    seed: 3048
    light: 1.00
    objects:
      - {id: o1, kind: green-lime, at: [0.81, -0.27]}
      - {id: o2, kind: green-apple, at: [0.71, -0.01]}
      - {id: o3, kind: red-cup, at: [0.70, 0.17]}
      - {id: o4, kind: yellow-can, at: [0.90, 0.16]}
    actions:
      - {action: slide, object: o2, to: [0.72, -0.15]}
    command:
      text: "Robot, please point at the lime."
      action: point
      refer: {kind: green-lime}
      construction: [paraphrase, requests]
    expected: {action: point, targets: [o1]}
  - id: para-049
    seed: 3049
    light: 1.12
    objects:
      - {id: o1, kind: red-can, at: [0.66, -0.02]}
      - {id: o2, kind: yellow-lemon, at: [0.70, -0.30]}
      - {id: o3, kind: green-cup, at: [0.89, -0.08]}
      - {id: o4, kind: red-box, at: [0.71, 0.22]}
    actions:
      - {action: move-away-from, object: o2, to: [0.86, -0.29]}
    command:
      text: "Hey robot, can you pass me the tin?"
      action: pick-up
      refer: {class: can}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-050
    seed: 3050
    light: 0.91
    objects:
      - {id: o1, kind: red-cup, at: [0.67, 0.04]}
      - {id: o2, kind: yellow-cup, at: [0.90, 0.26]}
      - {id: o3, kind: green-lime, at: [0.73, 0.27]}
      - {id: o4, kind: yellow-box, at: [0.77, -0.30]}
    actions:
      - {action: slide, object: o2, to: [0.90, 0.12]}
    command:
      text: "Okay, pack the red mug up."
      action: pack-up
      refer: {class: cup, colour: red}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1]}
  - id: para-051
    seed: 3051
    light: 1.03
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.66, -0.24]}
      - {id: o2, kind: red-apple, at: [0.71, 0.08]}
      - {id: o3, kind: green-box, at: [0.86, 0.22]}
      - {id: o4, kind: red-can, at: [0.86, -0.14]}
    actions:
      - {action: slide, object: o2, to: [0.71, -0.06]}
    command:
      text: "Now, could you pick the little lemon up?"
      action: pick-up
      refer: {kind: yellow-lemon}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-052
    seed: 3052
    light: 1.15
    objects:
      - {id: o1, kind: green-box, at: [0.87, 0.01]}
      - {id: o2, kind: yellow-box, at: [0.69, -0.17]}
      - {id: o3, kind: red-cup, at: [0.90, 0.21]}
      - {id: o4, kind: green-lime, at: [0.71, 0.04]}
    actions:
      - {action: move-toward, object: o3, to: [0.74, 0.21]}
    command:
      text: "I'd like you to put the green box away."
      action: pack-up
      refer: {class: box, colour: green}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1]}
  - id: para-053
    seed: 3053
    light: 0.94
    objects:
      - {id: o1, kind: red-apple, at: [0.80, -0.03]}
      - {id: o2, kind: green-apple, at: [0.76, 0.21]}
      - {id: o3, kind: yellow-lemon, at: [0.65, -0.09]}
      - {id: o4, kind: yellow-can, at: [0.69, -0.27]}
    actions:
      - {action: slide, object: o3, to: [0.65, 0.05]}
    command:
      text: "Let's put the apples away."
      action: pack-up
      refer: {and: [{kind: red-apple}, {kind: green-apple}]}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-054
    seed: 3054
    light: 1.06
    objects:
      - {id: o1, kind: yellow-can, at: [0.82, 0.22]}
      - {id: o2, kind: red-can, at: [0.65, -0.20]}
      - {id: o3, kind: red-cup, at: [0.81, -0.21]}
      - {id: o4, kind: green-lime, at: [0.86, 0.07]}
    actions:
      - {action: slide, object: o3, to: [0.81, -0.07]}
    command:
      text: "Go ahead and pick up the large can."
      action: pick-up
      refer: {class: can, size: large}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-055
    seed: 3055
    light: 0.85
    objects:
      - {id: o1, kind: red-can, at: [0.90, -0.24]}
      - {id: o2, kind: yellow-can, at: [0.72, -0.16]}
      - {id: o3, kind: yellow-box, at: [0.73, 0.04]}
      - {id: o4, kind: green-apple, at: [0.67, 0.26]}
    actions:
      - {action: move-away-from, object: o4, to: [0.82, 0.25]}
    command:
      text: "Would you please point out the small tin?"
      action: point
      refer: {class: can, size: small}
      construction: [paraphrase, requests]
    expected: {action: point, targets: [o1]}
  - id: para-056
    seed: 3056
    light: 0.97
    objects:
      - {id: o1, kind: yellow-cup, at: [0.79, -0.03]}
      - {id: o2, kind: green-cup, at: [0.88, 0.24]}
      - {id: o3, kind: red-apple, at: [0.70, 0.28]}
      - {id: o4, kind: red-box, at: [0.83, -0.27]}
    actions:
      - {action: slide, object: o2, to: [0.89, 0.11]}
    command:
      text: "Pass me the yellow cup, would you?"
      action: pick-up
      refer: {class: cup, colour: yellow}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-057
    seed: 3057
    light: 1.09
    objects:
      - {id: o1, kind: green-apple, at: [0.69, 0.04]}
      - {id: o2, kind: red-apple, at: [0.76, -0.31]}
      - {id: o3, kind: green-lime, at: [0.86, -0.16]}
      - {id: o4, kind: yellow-cup, at: [0.88, 0.02]}
    actions:
      - {action: move-toward, object: o3, to: [0.71, -0.17]}
    command:
      text: "I need you to grab the green apple."
      action: pick-up
      refer: {kind: green-apple}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  - id: para-058
    seed: 3058
    light: 0.88
    objects:
      - {id: o1, kind: green-lime, at: [0.76, 0.20]}
      - {id: o2, kind: yellow-lemon, at: [0.89, -0.12]}
      - {id: o3, kind: green-cup, at: [0.90, 0.31]}
      - {id: o4, kind: red-can, at: [0.76, -0.21]}
    actions:
      - {action: slide, object: o2, to: [0.89, 0.01]}
    command:
      text: "Robot, where is the lime?"
      action: point
      refer: {kind: green-lime}
      construction: [paraphrase, requests]
    expected: {action: point, targets: [o1]}
  - id: para-059
    seed: 3059
    light: 1.00
    objects:
      - {id: o1, kind: red-cup, at: [0.78, 0.27]}
      - {id: o2, kind: red-can, at: [0.82, 0.01]}
      - {id: o3, kind: yellow-lemon, at: [0.67, 0.01]}
      - {id: o4, kind: green-box, at: [0.78, -0.22]}
    actions:
      - {action: slide, object: o3, to: [0.68, 0.16]}
    command:
      text: "Could you pack up the mug and the tin?"
      action: pack-up
      refer: {and: [{class: cup}, {class: can}]}
      construction: [paraphrase, requests]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-060
    seed: 3060
    light: 1.12
    objects:
      - {id: o1, kind: green-box, at: [0.70, -0.12]}
      - {id: o2, kind: red-box, at: [0.67, 0.25]}
      - {id: o3, kind: red-apple, at: [0.90, -0.12]}
      - {id: o4, kind: yellow-cup, at: [0.75, -0.31]}
    actions:
      - {action: move-away-from, object: o4, to: [0.88, -0.31]}
    command:
      text: "Hey, can you pass me the little crate?"
      action: pick-up
      refer: {class: box, size: small}
      construction: [paraphrase, requests]
    expected: {action: pick-up, targets: [o1]}
  # ---- person-events ----
  - id: para-061
    seed: 3061
    light: 0.91
    objects:
      - {id: o1, kind: red-box, at: [0.83, -0.24]}
      - {id: o2, kind: yellow-box, at: [0.71, 0.13]}
      - {id: o3, kind: yellow-lemon, at: [0.90, 0.18]}
      - {id: o4, kind: green-cup, at: [0.89, -0.02]}
    actions:
      - {action: slide, object: o2, to: [0.71, -0.02]}
      - {action: move-toward, object: o3, to: [0.77, 0.18]}
    command:
      text: "Pick up the box I slid."
      action: pick-up
      refer: {class: box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o2]}
  - id: para-062
    seed: 3062
    light: 1.03
    objects:
      - {id: o1, kind: green-box, at: [0.76, -0.10]}
      - {id: o2, kind: red-box, at: [0.69, 0.19]}
      - {id: o3, kind: red-cup, at: [0.66, -0.31]}
      - {id: o4, kind: green-lime, at: [0.89, -0.29]}
    actions:
      - {action: move-away-from, object: o1, to: [0.91, -0.10]}
      - {action: slide, object: o2, to: [0.69, 0.05]}
    command:
      text: "Pick up the box I slid."
      action: pick-up
      refer: {class: box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o2]}
  - id: para-063
    seed: 3063
    light: 1.15
    objects:
      - {id: o1, kind: red-cup, at: [0.76, 0.13]}
      - {id: o2, kind: yellow-cup, at: [0.78, -0.08]}
      - {id: o3, kind: green-box, at: [0.85, -0.28]}
      - {id: o4, kind: yellow-lemon, at: [0.65, -0.18]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.76, 0.13]}
    command:
      text: "Point at the mug I just put down."
      action: point
      refer: {class: cup, event: put-down}
      construction: [paraphrase, person-events]
    expected: {action: point, targets: [o1]}
  - id: para-064
    seed: 3064
    light: 0.94
    objects:
      - {id: o1, kind: yellow-can, at: [0.65, 0.31]}
      - {id: o2, kind: red-can, at: [0.91, -0.07]}
      - {id: o3, kind: green-apple, at: [0.65, 0.13]}
      - {id: o4, kind: yellow-box, at: [0.66, -0.24]}
    actions:
      - {action: move-away-from, object: o1, to: [0.80, 0.31]}
      - {action: move-toward, object: o2, to: [0.75, -0.07]}
    command:
      text: "Pack up the can that I moved closer to me."
      action: pack-up
      refer: {class: can, event: move-away-from}
      construction: [paraphrase, person-events]
    expected: {action: pack-up, targets: [o1]}
  - id: para-065
    seed: 3065
    light: 1.06
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.82, 0.13]}
      - {id: o2, kind: green-lime, at: [0.87, -0.26]}
      - {id: o3, kind: red-cup, at: [0.71, -0.13]}
      - {id: o4, kind: green-box, at: [0.74, 0.28]}
    actions:
      - {action: move-toward, object: o1, to: [0.67, 0.12]}
      - {action: slide, object: o2, to: [0.87, -0.11]}
    command:
      text: "Hand me the lemon I pushed away."
      action: pick-up
      refer: {kind: yellow-lemon, event: move-toward}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-066
    seed: 3066
    light: 0.85
    objects:
      - {id: o1, kind: green-box, at: [0.88, 0.10]}
      - {id: o2, kind: yellow-box, at: [0.79, -0.29]}
      - {id: o3, kind: red-apple, at: [0.68, 0.26]}
      - {id: o4, kind: yellow-can, at: [0.68, -0.06]}
    actions:
      - {action: slide, object: o1, to: [0.88, -0.06]}
      - {action: move-toward, object: o2, to: [0.63, -0.28]}
    command:
      text: "Grab the box that was slid."
      action: pick-up
      refer: {class: box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-067
    seed: 3067
    light: 0.97
    objects:
      - {id: o1, kind: yellow-box, at: [0.75, -0.06]}
      - {id: o2, kind: red-box, at: [0.87, 0.29]}
      - {id: o3, kind: yellow-lemon, at: [0.69, -0.26]}
      - {id: o4, kind: green-cup, at: [0.90, -0.17]}
    actions:
      - {action: slide, object: o1, to: [0.74, 0.08]}
      - {action: move-away-from, object: o3, to: [0.82, -0.26]}
    command:
      text: "Lift the crate you watched me nudge."
      action: pick-up
      refer: {class: box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-068
    seed: 3068
    light: 1.09
    objects:
      - {id: o1, kind: green-cup, at: [0.76, 0.02], held: true}
      - {id: o2, kind: red-cup, at: [0.87, 0.29]}
      - {id: o3, kind: yellow-box, at: [0.69, 0.31]}
      - {id: o4, kind: red-apple, at: [0.80, -0.24]}
    actions:
      - {action: put-down, object: o1, to: [0.76, 0.02]}
      - {action: slide, object: o2, to: [0.87, 0.13]}
    command:
      text: "Put away the glass that I set down."
      action: pack-up
      refer: {class: cup, event: put-down}
      construction: [paraphrase, person-events]
    expected: {action: pack-up, targets: [o1]}
  - id: para-069
    seed: 3069
    light: 0.88
    objects:
      - {id: o1, kind: red-apple, at: [0.68, -0.07]}
      - {id: o2, kind: green-lime, at: [0.81, -0.29]}
      - {id: o3, kind: yellow-cup, at: [0.67, 0.28]}
      - {id: o4, kind: red-box, at: [0.87, 0.16]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.68, -0.07]}
      - {action: slide, object: o2, to: [0.80, -0.13]}
    command:
      text: "Give me the apple I picked up earlier."
      action: pick-up
      refer: {kind: red-apple, event: pick-up}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-070
    seed: 3070
    light: 1.00
    objects:
      - {id: o1, kind: red-box, at: [0.78, 0.14]}
      - {id: o2, kind: green-box, at: [0.70, -0.27]}
      - {id: o3, kind: red-can, at: [0.87, -0.28]}
      - {id: o4, kind: yellow-lemon, at: [0.86, -0.11]}
    actions:
      - {action: slide, object: o2, to: [0.69, -0.12]}
      - {action: move-toward, object: o3, to: [0.73, -0.29]}
    command:
      text: "Lift the crate you watched me nudge."
      action: pick-up
      refer: {class: box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o2]}
  - id: para-071
    seed: 3071
    light: 1.12
    objects:
      - {id: o1, kind: red-cup, at: [0.85, 0.21]}
      - {id: o2, kind: yellow-cup, at: [0.77, -0.20]}
      - {id: o3, kind: green-lime, at: [0.86, -0.03]}
      - {id: o4, kind: yellow-box, at: [0.68, -0.03]}
    actions:
      - {action: move-away-from, object: o2, to: [0.92, -0.19]}
      - {action: move-toward, object: o1, to: [0.70, 0.21]}
    command:
      text: "Pack up the mug you saw me pull towards me."
      action: pack-up
      refer: {class: cup, event: move-away-from}
      construction: [paraphrase, person-events]
    expected: {action: pack-up, targets: [o2]}
  - id: para-072
    seed: 3072
    light: 0.91
    objects:
      - {id: o1, kind: green-lime, at: [0.90, -0.11]}
      - {id: o2, kind: yellow-lemon, at: [0.67, 0.12]}
      - {id: o3, kind: green-cup, at: [0.82, -0.23]}
      - {id: o4, kind: red-can, at: [0.89, 0.26]}
    actions:
      - {action: move-toward, object: o1, to: [0.75, -0.10]}
      - {action: move-away-from, object: o2, to: [0.82, 0.13]}
    command:
      text: "Point to the lime that has been moved further from me."
      action: point
      refer: {kind: green-lime, event: move-toward}
      construction: [paraphrase, person-events]
    expected: {action: point, targets: [o1]}
  - id: para-073
    seed: 3073
    light: 1.03
    objects:
      - {id: o1, kind: yellow-box, at: [0.80, 0.29], held: true}
      - {id: o2, kind: green-box, at: [0.77, -0.06]}
      - {id: o3, kind: red-cup, at: [0.84, -0.31]}
      - {id: o4, kind: green-lime, at: [0.69, -0.26]}
    actions:
      - {action: put-down, object: o1, to: [0.80, 0.29]}
      - {action: slide, object: o2, to: [0.77, 0.08]}
    command:
      text: "Tidy away the box that was placed on the table."
      action: pack-up
      refer: {class: box, event: put-down, on: table}
      construction: [paraphrase, person-events]
    expected: {action: pack-up, targets: [o1]}
  - id: para-074
    seed: 3074
    light: 1.15
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.90, -0.27]}
      - {id: o2, kind: green-apple, at: [0.74, 0.13]}
      - {id: o3, kind: red-cup, at: [0.81, -0.07]}
      - {id: o4, kind: green-box, at: [0.88, 0.24]}
    actions:
      - {action: move-toward, object: o3, to: [0.65, -0.07]}
      - {action: slide, object: o1, to: [0.89, -0.11]}
    command:
      text: "Pick up the lemon you saw me nudge."
      action: pick-up
      refer: {kind: yellow-lemon, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-075
    seed: 3075
    light: 0.94
    objects:
      - {id: o1, kind: green-cup, at: [0.76, -0.26]}
      - {id: o2, kind: red-cup, at: [0.79, -0.02]}
      - {id: o3, kind: yellow-lemon, at: [0.67, 0.26]}
      - {id: o4, kind: yellow-box, at: [0.84, 0.24]}
    actions:
      - {action: move-away-from, object: o1, to: [0.92, -0.26]}
      - {action: slide, object: o2, to: [0.78, -0.18]}
    command:
      text: "Lift the green cup that I brought closer."
      action: pick-up
      refer: {class: cup, colour: green, event: move-away-from}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-076
    seed: 3076
    light: 1.06
    objects:
      - {id: o1, kind: red-can, at: [0.71, 0.01]}
      - {id: o2, kind: yellow-can, at: [0.81, -0.15]}
      - {id: o3, kind: green-lime, at: [0.86, 0.05]}
      - {id: o4, kind: green-box, at: [0.66, 0.20]}
    actions:
      - {action: move-toward, object: o2, to: [0.67, -0.14]}
      - {action: pick-up, object: o1}
    command:
      text: "Clear away the soup can I took."
      action: pack-up
      refer: {kind: red-can, event: pick-up}
      construction: [paraphrase, person-events]
    expected: {action: pack-up, targets: [o1]}
  - id: para-077
    seed: 3077
    light: 0.85
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.85, -0.06]}
      - {id: o2, kind: red-apple, at: [0.89, -0.31]}
      - {id: o3, kind: green-cup, at: [0.66, -0.17]}
      - {id: o4, kind: yellow-can, at: [0.65, 0.12]}
    actions:
      - {action: slide, object: o1, to: [0.85, 0.09]}
      - {action: move-toward, object: o2, to: [0.74, -0.31]}
    command:
      text: "Pick up the lemon you saw me nudge."
      action: pick-up
      refer: {kind: yellow-lemon, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-078
    seed: 3078
    light: 0.97
    objects:
      - {id: o1, kind: yellow-box, at: [0.70, 0.25]}
      - {id: o2, kind: green-box, at: [0.80, 0.01]}
      - {id: o3, kind: red-apple, at: [0.66, -0.29]}
      - {id: o4, kind: red-cup, at: [0.85, -0.29]}
    actions:
      - {action: move-toward, object: o2, to: [0.65, 0.01]}
      - {action: move-away-from, object: o1, to: [0.84, 0.25]}
    command:
      text: "Point at the box that was moved away from me."
      action: point
      refer: {class: box, event: move-toward}
      construction: [paraphrase, person-events]
    expected: {action: point, targets: [o2]}
  - id: para-079
    seed: 3079
    light: 1.09
    objects:
      - {id: o1, kind: yellow-cup, at: [0.76, 0.28]}
      - {id: o2, kind: red-cup, at: [0.77, -0.06]}
      - {id: o3, kind: green-lime, at: [0.87, 0.19]}
      - {id: o4, kind: red-box, at: [0.88, -0.28]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.76, 0.28]}
      - {action: slide, object: o2, to: [0.77, 0.07]}
    command:
      text: "Pass me the mug that I have put back down."
      action: pick-up
      refer: {class: cup, event: put-down}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-080
    seed: 3080
    light: 0.88
    objects:
      - {id: o1, kind: red-can, at: [0.82, 0.14]}
      - {id: o2, kind: yellow-can, at: [0.77, -0.03]}
      - {id: o3, kind: yellow-lemon, at: [0.76, -0.23]}
      - {id: o4, kind: green-box, at: [0.88, 0.30]}
    actions:
      - {action: move-toward, object: o1, to: [0.67, 0.14]}
      - {action: move-toward, object: o2, to: [0.64, -0.03]}
    command:
      text: "Pick up the small can that you saw me push away from me a minute ago."
      action: pick-up
      refer: {class: can, size: small, event: move-toward}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o1]}
  - id: para-081
    seed: 3081
    light: 1.00
    objects:
      - {id: o1, kind: yellow-box, at: [0.85, 0.10]}
      - {id: o2, kind: green-box, at: [0.73, -0.05]}
      - {id: o3, kind: yellow-lemon, at: [0.88, -0.17]}
      - {id: o4, kind: red-cup, at: [0.67, -0.25]}
    actions:
      - {action: slide, object: o1, to: [0.85, 0.23]}
      - {action: slide, object: o2, to: [0.72, 0.09]}
      - {action: pick-up, object: o3}
    command:
      text: "Show me the yellow box that I slid to the right before I picked up the lemon."
      action: point
      refer: {kind: yellow-box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: point, targets: [o1]}
  - id: para-082
    seed: 3082
    light: 1.12
    objects:
      - {id: o1, kind: red-apple, at: [0.66, -0.10]}
      - {id: o2, kind: yellow-cup, at: [0.66, 0.26]}
      - {id: o3, kind: green-box, at: [0.85, -0.07]}
      - {id: o4, kind: red-can, at: [0.80, -0.31]}
    actions:
      - {action: slide, object: o2, to: [0.66, 0.10]}
      - {action: move-toward, object: o4, to: [0.66, -0.31]}
    command:
      text: "Give me the one I slid."
      action: pick-up
      refer: {class: object, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o2]}
  - id: para-083
    seed: 3083
    light: 0.91
    objects:
      - {id: o1, kind: green-cup, at: [0.85, 0.26], held: true}
      - {id: o2, kind: yellow-cup, at: [0.84, -0.28]}
      - {id: o3, kind: red-apple, at: [0.74, -0.13]}
      - {id: o4, kind: yellow-lemon, at: [0.82, 0.07]}
    actions:
      - {action: put-down, object: o1, to: [0.85, 0.26]}
    command:
      text: "Point at the mug I just put down."
      action: point
      refer: {class: cup, event: put-down}
      construction: [paraphrase, person-events]
    expected: {action: point, targets: [o1]}
  - id: para-084
    seed: 3084
    light: 1.03
    objects:
      - {id: o1, kind: red-box, at: [0.71, 0.18]}
      - {id: o2, kind: yellow-box, at: [0.89, -0.24]}
      - {id: o3, kind: green-lime, at: [0.66, -0.26]}
      - {id: o4, kind: red-can, at: [0.74, -0.09]}
    actions:
      - {action: move-away-from, object: o1, to: [0.87, 0.18]}
      - {action: slide, object: o2, to: [0.89, -0.10]}
    command:
      text: "Grab the box that was slid."
      action: pick-up
      refer: {class: box, event: slide}
      construction: [paraphrase, person-events]
    expected: {action: pick-up, targets: [o2]}
  - id: para-085
    seed: 3085
    light: 1.15
    objects:
      - {id: o1, kind: green-cup, at: [0.76, -0.04]}
      - {id: o2, kind: red-cup, at: [0.69, 0.27]}
      - {id: o3, kind: yellow-lemon, at: [0.87, 0.27]}
      - {id: o4, kind: red-box, at: [0.76, -0.28]}
    actions:
      - {action: slide, object: o2, to: [0.69, 0.13]}
      - {action: move-away-from, object: o1, to: [0.91, -0.04]}
    command:
      text: "Pack up the mug you saw me pull towards me."
      action: pack-up
      refer: {class: cup, event: move-away-from}
      construction: [paraphrase, person-events]
    expected: {action: pack-up, targets: [o1]}
  - id: para-086
    seed: 3086
    light: 0.94
    objects:
      - {id: o1, kind: red-box, at: [0.78, -0.28]}
      - {id: o2, kind: yellow-box, at: [0.80, 0.12]}
      - {id: o3, kind: green-cup, at: [0.86, 0.28]}
      - {id: o4, kind: green-lime, at: [0.66, -0.02]}
    actions:
      - {action: move-toward, object: o1, to: [0.65, -0.27]}
      - {action: slide, object: o2, to: [0.81, -0.04]}
    command:
      text: "Point at the box that was moved away from me."
      action: point
      refer: {class: box, event: move-toward}
      construction: [paraphrase, person-events]
    expected: {action: point, targets: [o1]}
  # ---- statements ----
  - id: para-087
    seed: 3087
    light: 1.06
    objects:
      - {id: o1, kind: green-cup, at: [0.87, 0.22]}
      - {id: o2, kind: red-cup, at: [0.67, 0.06]}
      - {id: o3, kind: yellow-lemon, at: [0.86, 0.00]}
      - {id: o4, kind: red-box, at: [0.85, -0.27]}
    actions:
      - {action: slide, object: o2, to: [0.68, -0.08]}
    sentences:
      - text: "My cup is green."
        before: 0
        fact: mine
        refer: {class: cup, colour: green}
    command:
      text: "Hand me my cup."
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-088
    seed: 3088
    light: 0.85
    objects:
      - {id: o1, kind: green-cup, at: [0.65, -0.06]}
      - {id: o2, kind: yellow-cup, at: [0.84, 0.11]}
      - {id: o3, kind: red-cup, at: [0.88, -0.25]}
      - {id: o4, kind: red-apple, at: [0.89, 0.30]}
    actions:
      - {action: move-toward, object: o4, to: [0.76, 0.30]}
    sentences:
      - text: "My cup is one of the small ones."
        before: 0
        fact: mine
        refer: {class: cup, size: small}
    command:
      text: "Can you pick my mug up, please?"
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-089
    seed: 3089
    light: 0.97
    objects:
      - {id: o1, kind: yellow-cup, at: [0.79, 0.21]}
      - {id: o2, kind: red-cup, at: [0.88, -0.28]}
      - {id: o3, kind: green-lime, at: [0.70, -0.17]}
      - {id: o4, kind: yellow-box, at: [0.89, -0.00]}
    actions:
      - {action: slide, object: o3, to: [0.70, -0.03]}
    sentences:
      - text: "My mug is the yellow one."
        before: 0
        fact: mine
        refer: {class: cup, colour: yellow}
    command:
      text: "Hand me my cup."
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-090
    seed: 3090
    light: 1.09
    objects:
      - {id: o1, kind: green-cup, at: [0.84, 0.02]}
      - {id: o2, kind: yellow-cup, at: [0.68, 0.18]}
      - {id: o3, kind: red-can, at: [0.89, -0.21]}
      - {id: o4, kind: yellow-lemon, at: [0.87, 0.30]}
    actions:
      - {action: move-toward, object: o3, to: [0.74, -0.21]}
    sentences:
      - text: "My glass is the small one."
        after: 0
        fact: mine
        refer: {class: cup, size: small}
    command:
      text: "Can you pick my mug up, please?"
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-091
    seed: 3091
    light: 0.88
    objects:
      - {id: o1, kind: yellow-cup, at: [0.88, 0.15]}
      - {id: o2, kind: green-cup, at: [0.85, -0.11]}
      - {id: o3, kind: red-apple, at: [0.69, -0.31]}
      - {id: o4, kind: green-box, at: [0.67, 0.03]}
    actions:
      - {action: move-away-from, object: o3, to: [0.83, -0.31]}
    sentences:
      - text: "The yellow mug is my favourite."
        before: 0
        fact: favourite
        refer: {class: cup, colour: yellow}
    command:
      text: "Show me my favourite mug."
      action: point
      refer: {class: cup, fact: favourite}
      construction: [paraphrase, statements]
    expected: {action: point, targets: [o1]}
  - id: para-092
    seed: 3092
    light: 1.00
    objects:
      - {id: o1, kind: green-cup, at: [0.89, 0.01]}
      - {id: o2, kind: red-cup, at: [0.81, -0.30]}
      - {id: o3, kind: yellow-can, at: [0.80, 0.28]}
      - {id: o4, kind: green-lime, at: [0.80, 0.12]}
    actions:
      - {action: move-toward, object: o3, to: [0.67, 0.28]}
    sentences:
      - text: "My favourite mug is the green one."
        after: 0
        fact: favourite
        refer: {class: cup, colour: green}
    command:
      text: "Show me my favourite mug."
      action: point
      refer: {class: cup, fact: favourite}
      construction: [paraphrase, statements]
    expected: {action: point, targets: [o1]}
  - id: para-093
    seed: 3093
    light: 1.12
    objects:
      - {id: o1, kind: red-cup, at: [0.69, 0.17]}
      - {id: o2, kind: yellow-cup, at: [0.84, 0.29]}
      - {id: o3, kind: yellow-lemon, at: [0.86, -0.27]}
      - {id: o4, kind: red-box, at: [0.88, -0.03]}
    actions:
      - {action: move-toward, object: o3, to: [0.72, -0.27]}
    sentences:
      - text: "So, the red mug is really my favourite."
        before: 0
        fact: favourite
        refer: {class: cup, colour: red}
    command:
      text: "Show me my favourite mug."
      action: point
      refer: {class: cup, fact: favourite}
      construction: [paraphrase, statements]
    expected: {action: point, targets: [o1]}
  - id: para-094
    seed: 3094
    light: 0.91
    objects:
      - {id: o1, kind: red-cup, at: [0.67, 0.20], held: true}
      - {id: o2, kind: yellow-cup, at: [0.69, -0.09]}
      - {id: o3, kind: green-apple, at: [0.84, -0.18]}
      - {id: o4, kind: yellow-box, at: [0.87, 0.18]}
    actions:
      - {action: put-down, object: o1, to: [0.67, 0.20]}
      - {action: slide, object: o2, to: [0.69, 0.04]}
    sentences:
      - text: "The mug that I put down is my favourite."
        after: 1
        fact: favourite
        refer: {class: cup, event: put-down}
    command:
      text: "Show me my favourite mug."
      action: point
      refer: {class: cup, fact: favourite}
      construction: [paraphrase, statements]
    expected: {action: point, targets: [o1]}
  - id: para-095
    seed: 3095
    light: 1.03
    objects:
      - {id: o1, kind: red-cup, at: [0.73, 0.11]}
      - {id: o2, kind: green-cup, at: [0.87, -0.13]}
      - {id: o3, kind: green-lime, at: [0.69, -0.20]}
      - {id: o4, kind: yellow-can, at: [0.88, 0.24]}
    actions:
      - {action: slide, object: o3, to: [0.69, -0.04]}
    sentences:
      - text: "The red cup is fragile."
        before: 0
        fact: fragile
        refer: {class: cup, colour: red}
    command:
      text: "Carefully lift the fragile mug."
      action: pick-up
      refer: {class: cup, fact: fragile}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-096
    seed: 3096
    light: 1.15
    objects:
      - {id: o1, kind: red-box, at: [0.81, -0.28]}
      - {id: o2, kind: green-cup, on: o1}
      - {id: o3, kind: yellow-cup, at: [0.83, 0.23]}
      - {id: o4, kind: yellow-lemon, at: [0.71, 0.00]}
    actions:
      - {action: slide, object: o4, to: [0.70, 0.16]}
    sentences:
      - text: "The glass on the box is fragile."
        before: 0
        fact: fragile
        refer: {class: cup, on: box}
    command:
      text: "Carefully lift the fragile mug."
      action: pick-up
      refer: {class: cup, fact: fragile}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o2]}
  - id: para-097
    seed: 3097
    light: 0.94
    objects:
      - {id: o1, kind: red-cup, at: [0.85, -0.31]}
      - {id: o2, kind: green-cup, at: [0.76, -0.06]}
      - {id: o3, kind: red-apple, at: [0.78, 0.18]}
      - {id: o4, kind: yellow-box, at: [0.69, -0.22]}
    actions:
      - {action: move-toward, object: o3, to: [0.62, 0.18]}
    sentences:
      - text: "The mug and the glass are both fragile."
        before: 0
        fact: fragile
        refer: {class: cup, plural: true}
    command:
      text: "Tidy away the fragile glasses."
      action: pack-up
      refer: {class: cup, fact: fragile, plural: true}
      construction: [paraphrase, statements]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-098
    seed: 3098
    light: 1.06
    objects:
      - {id: o1, kind: green-cup, at: [0.67, -0.14]}
      - {id: o2, kind: red-cup, at: [0.82, 0.18]}
      - {id: o3, kind: yellow-cup, at: [0.67, 0.29]}
      - {id: o4, kind: green-lime, at: [0.80, -0.27]}
    actions:
      - {action: slide, object: o4, to: [0.80, -0.11]}
    sentences:
      - text: "The little glass is really fragile."
        after: 0
        fact: fragile
        refer: {class: cup, size: small}
    command:
      text: "Carefully lift the fragile mug."
      action: pick-up
      refer: {class: cup, fact: fragile}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-099
    seed: 3099
    light: 0.85
    objects:
      - {id: o1, kind: red-apple, at: [0.65, -0.01]}
      - {id: o2, kind: red-cup, at: [0.78, 0.23]}
      - {id: o3, kind: green-lime, at: [0.83, -0.04]}
      - {id: o4, kind: yellow-box, at: [0.69, -0.21]}
    actions:
      - {action: slide, object: o3, to: [0.83, -0.18]}
    sentences:
      - text: "My breakfast is the apple and the mug."
        before: 0
        fact: breakfast
        refer: {and: [{kind: red-apple}, {class: cup}]}
    command:
      text: "Give me my breakfast."
      action: pick-up
      refer: {fact: breakfast, plural: true}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1, o2]}
  - id: para-100
    seed: 3100
    light: 0.97
    objects:
      - {id: o1, kind: yellow-box, at: [0.89, -0.09]}
      - {id: o2, kind: red-apple, at: [0.71, 0.23]}
      - {id: o3, kind: green-cup, at: [0.72, -0.17]}
      - {id: o4, kind: red-can, at: [0.84, -0.28]}
    actions:
      - {action: slide, object: o3, to: [0.72, -0.02]}
    sentences:
      - text: "My breakfast is yellow."
        before: 0
        fact: breakfast
        refer: {colour: yellow}
    command:
      text: "Give me my breakfast."
      action: pick-up
      refer: {fact: breakfast}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-101
    seed: 3101
    light: 1.09
    objects:
      - {id: o1, kind: green-box, at: [0.67, 0.05]}
      - {id: o2, kind: red-box, at: [0.87, 0.29]}
      - {id: o3, kind: yellow-lemon, at: [0.66, -0.14]}
      - {id: o4, kind: yellow-cup, at: [0.87, -0.24]}
    actions:
      - {action: move-away-from, object: o1, to: [0.82, 0.04]}
      - {action: slide, object: o3, to: [0.66, 0.01]}
    sentences:
      - text: "The box I moved closer to me is my breakfast."
        after: 1
        fact: breakfast
        refer: {class: box, event: move-away-from}
    command:
      text: "Give me my breakfast."
      action: pick-up
      refer: {fact: breakfast}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-102
    seed: 3102
    light: 0.88
    objects:
      - {id: o1, kind: green-apple, at: [0.83, 0.17]}
      - {id: o2, kind: yellow-cup, at: [0.84, -0.01]}
      - {id: o3, kind: yellow-lemon, at: [0.69, -0.08]}
      - {id: o4, kind: red-box, at: [0.85, -0.29]}
    actions:
      - {action: slide, object: o3, to: [0.70, 0.05]}
    sentences:
      - text: "My breakfast is the apple and the mug."
        before: 0
        fact: breakfast
        refer: {and: [{kind: green-apple}, {class: cup}]}
      - text: "My breakfast isn't the apple."
        after: 0
        fact: breakfast
        negated: true
        refer: {kind: green-apple}
    command:
      text: "Give me my breakfast."
      action: pick-up
      refer: {fact: breakfast}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o2]}
  - id: para-103
    seed: 3103
    light: 1.00
    objects:
      - {id: o1, kind: yellow-can, at: [0.76, 0.15]}
      - {id: o2, kind: red-apple, at: [0.66, -0.23]}
      - {id: o3, kind: green-cup, at: [0.87, -0.01]}
      - {id: o4, kind: yellow-box, at: [0.88, -0.28]}
    actions:
      - {action: move-toward, object: o3, to: [0.73, -0.01]}
    sentences:
      - text: "The tin is my lunch."
        before: 0
        fact: lunch
        refer: {class: can}
    command:
      text: "Could you put my lunch away?"
      action: pack-up
      refer: {fact: lunch}
      construction: [paraphrase, statements]
    expected: {action: pack-up, targets: [o1]}
  - id: para-104
    seed: 3104
    light: 1.12
    objects:
      - {id: o1, kind: red-can, at: [0.86, 0.07]}
      - {id: o2, kind: green-lime, at: [0.89, 0.25]}
      - {id: o3, kind: yellow-can, at: [0.90, -0.11]}
      - {id: o4, kind: red-cup, at: [0.71, 0.28]}
    actions:
      - {action: slide, object: o4, to: [0.70, 0.12]}
    sentences:
      - text: "My lunch is the soup can and the lime."
        before: 0
        fact: lunch
        refer: {and: [{kind: red-can}, {kind: green-lime}]}
    command:
      text: "Could you put my lunch away?"
      action: pack-up
      refer: {fact: lunch, plural: true}
      construction: [paraphrase, statements]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-105
    seed: 3105
    light: 0.91
    objects:
      - {id: o1, kind: red-can, at: [0.76, -0.13]}
      - {id: o2, kind: green-lime, at: [0.90, -0.02]}
      - {id: o3, kind: yellow-lemon, at: [0.86, 0.26]}
      - {id: o4, kind: green-box, at: [0.65, 0.17]}
    actions:
      - {action: slide, object: o3, to: [0.85, 0.13]}
    sentences:
      - text: "My lunch is the soup can and the lime."
        before: 0
        fact: lunch
        refer: {and: [{kind: red-can}, {kind: green-lime}]}
      - text: "No, the lime isn't my lunch."
        after: 0
        fact: lunch
        negated: true
        refer: {kind: green-lime}
    command:
      text: "Could you put my lunch away?"
      action: pack-up
      refer: {fact: lunch}
      construction: [paraphrase, statements]
    expected: {action: pack-up, targets: [o1]}
  - id: para-106
    seed: 3106
    light: 1.03
    objects:
      - {id: o1, kind: yellow-box, at: [0.70, 0.27]}
      - {id: o2, kind: green-box, at: [0.84, -0.29]}
      - {id: o3, kind: red-apple, at: [0.72, 0.05]}
      - {id: o4, kind: green-cup, at: [0.73, -0.12]}
    actions:
      - {action: move-toward, object: o2, to: [0.71, -0.29]}
      - {action: move-away-from, object: o1, to: [0.85, 0.28]}
    sentences:
      - text: "The box I moved closer to me is my breakfast."
        after: 1
        fact: breakfast
        refer: {class: box, event: move-away-from}
    command:
      text: "Give me my breakfast."
      action: pick-up
      refer: {fact: breakfast}
      construction: [paraphrase, statements]
    expected: {action: pick-up, targets: [o1]}
  - id: para-107
    seed: 3107
    light: 1.15
    objects:
      - {id: o1, kind: red-box, at: [0.74, 0.24]}
      - {id: o2, kind: green-box, at: [0.69, -0.26]}
      - {id: o3, kind: yellow-lemon, at: [0.82, 0.00]}
      - {id: o4, kind: red-cup, at: [0.66, -0.06]}
    actions:
      - {action: slide, object: o3, to: [0.82, -0.13]}
    sentences:
      - text: "The cracker box is for my lunch."
        before: 0
        fact: lunch
        refer: {kind: red-box}
    command:
      text: "Could you put my lunch away?"
      action: pack-up
      refer: {fact: lunch}
      construction: [paraphrase, statements]
    expected: {action: pack-up, targets: [o1]}
  - id: para-108
    seed: 3108
    light: 0.94
    objects:
      - {id: o1, kind: red-can, at: [0.69, -0.07]}
      - {id: o2, kind: yellow-lemon, at: [0.85, 0.01]}
      - {id: o3, kind: green-cup, at: [0.73, 0.27]}
      - {id: o4, kind: red-apple, at: [0.71, -0.31]}
    actions:
      - {action: slide, object: o3, to: [0.73, 0.11]}
    sentences:
      - text: "The lemon isn't my lunch."
        before: 0
        fact: lunch
        negated: true
        refer: {kind: yellow-lemon}
      - text: "The tin is just my lunch."
        after: 0
        fact: lunch
        refer: {class: can}
    command:
      text: "Could you put my lunch away?"
      action: pack-up
      refer: {fact: lunch}
      construction: [paraphrase, statements]
    expected: {action: pack-up, targets: [o1]}
  # ---- pronouns ----
  - id: para-109
    seed: 3109
    light: 1.06
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.76, 0.23]}
      - {id: o2, kind: green-lime, at: [0.91, -0.27]}
      - {id: o3, kind: red-cup, at: [0.73, -0.13]}
      - {id: o4, kind: green-box, at: [0.84, 0.02]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.76, 0.23]}
    sentences:
      - text: "I picked up the lemon."
        after: 1
        refer: {kind: yellow-lemon, event: pick-up}
    command:
      text: "Pick it up."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-110
    seed: 3110
    light: 0.85
    objects:
      - {id: o1, kind: red-cup, at: [0.86, 0.01], held: true}
      - {id: o2, kind: yellow-cup, at: [0.80, -0.22]}
      - {id: o3, kind: green-lime, at: [0.71, 0.19]}
      - {id: o4, kind: yellow-box, at: [0.90, 0.19]}
    actions:
      - {action: put-down, object: o1, to: [0.86, 0.01]}
    sentences:
      - text: "I put down the red cup."
        after: 0
        refer: {class: cup, colour: red, event: put-down}
    command:
      text: "Point at it."
      action: point
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: point, targets: [o1]}
  - id: para-111
    seed: 3111
    light: 0.97
    objects:
      - {id: o1, kind: yellow-box, at: [0.67, 0.15]}
      - {id: o2, kind: yellow-lemon, at: [0.87, -0.30]}
      - {id: o3, kind: red-cup, at: [0.86, 0.17]}
      - {id: o4, kind: red-can, at: [0.72, -0.23]}
    actions:
      - {action: slide, object: o1, to: [0.66, 0.00]}
      - {action: move-toward, object: o3, to: [0.73, 0.17]}
    sentences:
      - text: "I slid the box to the left."
        after: 1
        refer: {class: box, event: slide}
    command:
      text: "Lift it."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-112
    seed: 3112
    light: 1.09
    objects:
      - {id: o1, kind: red-cup, at: [0.65, 0.13]}
      - {id: o2, kind: red-apple, at: [0.70, -0.26]}
      - {id: o3, kind: yellow-box, at: [0.88, -0.09]}
      - {id: o4, kind: green-lime, at: [0.70, -0.01]}
    actions:
      - {action: move-away-from, object: o1, to: [0.79, 0.14]}
    sentences:
      - text: "I moved the mug closer to me."
        after: 0
        refer: {class: cup, event: move-away-from}
    command:
      text: "Put it away."
      action: pack-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pack-up, targets: [o1]}
  - id: para-113
    seed: 3113
    light: 0.88
    objects:
      - {id: o1, kind: yellow-can, at: [0.83, -0.19]}
      - {id: o2, kind: yellow-lemon, at: [0.69, 0.10]}
      - {id: o3, kind: green-cup, at: [0.81, -0.03]}
      - {id: o4, kind: red-box, at: [0.84, 0.29]}
    actions:
      - {action: move-toward, object: o1, to: [0.69, -0.18]}
    sentences:
      - text: "I pushed the can away from me."
        after: 0
        refer: {class: can, event: move-toward}
    command:
      text: "Grab it, please."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-114
    seed: 3114
    light: 1.00
    objects:
      - {id: o1, kind: red-box, at: [0.82, 0.17]}
      - {id: o2, kind: yellow-box, at: [0.73, -0.13]}
      - {id: o3, kind: red-apple, at: [0.78, -0.30]}
      - {id: o4, kind: green-cup, at: [0.90, -0.18]}
    actions:
      - {action: slide, object: o4, to: [0.90, -0.03]}
    sentences:
      - text: "The cracker box is my snack."
        after: 0
        fact: snack
        refer: {kind: red-box}
    command:
      text: "Pick it up."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-115
    seed: 3115
    light: 1.12
    objects:
      - {id: o1, kind: red-can, at: [0.72, -0.03]}
      - {id: o2, kind: yellow-lemon, at: [0.86, 0.01]}
      - {id: o3, kind: yellow-cup, at: [0.74, -0.27]}
      - {id: o4, kind: green-box, at: [0.66, 0.30]}
    actions:
      - {action: slide, object: o2, to: [0.87, 0.16]}
    sentences:
      - text: "The tin is my lunch."
        after: 0
        fact: lunch
        refer: {class: can}
    command:
      text: "Put it away."
      action: pack-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pack-up, targets: [o1]}
  - id: para-116
    seed: 3116
    light: 0.91
    objects:
      - {id: o1, kind: red-can, at: [0.88, -0.08]}
      - {id: o2, kind: green-lime, at: [0.88, -0.23]}
      - {id: o3, kind: yellow-cup, at: [0.67, 0.12]}
      - {id: o4, kind: red-apple, at: [0.90, 0.10]}
    actions:
      - {action: slide, object: o3, to: [0.66, -0.03]}
    sentences:
      - text: "My lunch is the soup can and the lime."
        after: 0
        fact: lunch
        refer: {and: [{kind: red-can}, {kind: green-lime}]}
    command:
      text: "Pack them up."
      action: pack-up
      refer: {it: true, plural: true}
      construction: [paraphrase, pronouns]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-117
    seed: 3117
    light: 1.03
    objects:
      - {id: o1, kind: yellow-can, at: [0.83, 0.24]}
      - {id: o2, kind: green-box, at: [0.82, -0.07]}
      - {id: o3, kind: yellow-lemon, at: [0.87, -0.30]}
      - {id: o4, kind: red-cup, at: [0.69, 0.08]}
    actions:
      - {action: move-toward, object: o3, to: [0.71, -0.29]}
    sentences:
      - text: "Both the tin and the box are mine."
        after: 0
        fact: mine
        refer: {and: [{class: can}, {class: box}]}
    command:
      text: "Put both of them away."
      action: pack-up
      refer: {it: true, plural: true}
      construction: [paraphrase, pronouns]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-118
    seed: 3118
    light: 1.15
    objects:
      - {id: o1, kind: red-cup, at: [0.84, -0.01]}
      - {id: o2, kind: yellow-cup, at: [0.70, -0.31]}
      - {id: o3, kind: green-lime, at: [0.70, 0.11]}
      - {id: o4, kind: red-box, at: [0.88, 0.26]}
    actions:
      - {action: slide, object: o3, to: [0.69, -0.02]}
    sentences:
      - text: "The mug and the glass are both fragile."
        after: 0
        fact: fragile
        refer: {class: cup, plural: true}
    command:
      text: "Could you put them away, please?"
      action: pack-up
      refer: {it: true, plural: true}
      construction: [paraphrase, pronouns]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-119
    seed: 3119
    light: 0.94
    objects:
      - {id: o1, kind: yellow-cup, at: [0.68, 0.03]}
      - {id: o2, kind: red-cup, at: [0.69, -0.18]}
      - {id: o3, kind: yellow-lemon, at: [0.84, -0.10]}
      - {id: o4, kind: green-box, at: [0.86, 0.09]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.68, 0.03]}
    sentences:
      - text: "I grabbed the yellow mug."
        after: 1
        refer: {class: cup, colour: yellow, event: pick-up}
    command:
      text: "Hand it to me."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-120
    seed: 3120
    light: 1.06
    objects:
      - {id: o1, kind: red-box, at: [0.88, 0.14]}
      - {id: o2, kind: green-box, at: [0.85, -0.25]}
      - {id: o3, kind: red-apple, at: [0.67, 0.29]}
      - {id: o4, kind: yellow-can, at: [0.67, -0.20]}
    actions:
      - {action: slide, object: o1, to: [0.88, -0.00]}
      - {action: move-away-from, object: o3, to: [0.82, 0.28]}
    sentences:
      - text: "I shoved the cracker box aside."
        after: 1
        refer: {kind: red-box, event: slide}
    command:
      text: "Can you pick that one up?"
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-121
    seed: 3121
    light: 0.85
    objects:
      - {id: o1, kind: green-lime, at: [0.87, 0.14], held: true}
      - {id: o2, kind: yellow-lemon, at: [0.75, -0.12]}
      - {id: o3, kind: green-cup, at: [0.74, 0.12]}
      - {id: o4, kind: yellow-box, at: [0.89, -0.26]}
    actions:
      - {action: put-down, object: o1, to: [0.87, 0.14]}
    sentences:
      - text: "I placed the lime back on the table."
        after: 0
        refer: {kind: green-lime, event: put-down, on: table}
    command:
      text: "Show me that one."
      action: point
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: point, targets: [o1]}
  - id: para-122
    seed: 3122
    light: 0.97
    objects:
      - {id: o1, kind: yellow-box, at: [0.87, -0.14]}
      - {id: o2, kind: red-box, at: [0.78, 0.18]}
      - {id: o3, kind: green-lime, at: [0.75, -0.24]}
      - {id: o4, kind: red-cup, at: [0.68, -0.09]}
    actions:
      - {action: pick-up, object: o1}
      - {action: put-down, object: o1, to: [0.87, -0.14]}
    sentences:
      - text: "You watched me lift the yellow box."
        after: 1
        refer: {class: box, colour: yellow, event: pick-up}
    command:
      text: "Give me that."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-123
    seed: 3123
    light: 1.09
    objects:
      - {id: o1, kind: green-lime, at: [0.76, -0.01]}
      - {id: o2, kind: red-apple, at: [0.81, 0.30]}
      - {id: o3, kind: yellow-cup, at: [0.71, -0.29]}
      - {id: o4, kind: red-can, at: [0.87, 0.09]}
    actions:
      - {action: slide, object: o3, to: [0.71, -0.15]}
    sentences:
      - text: "Uh, um, the lime is my snack."
        after: 0
        fact: snack
        refer: {kind: green-lime}
    command:
      text: "Pick it up."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-124
    seed: 3124
    light: 0.88
    objects:
      - {id: o1, kind: green-box, at: [0.73, -0.22]}
      - {id: o2, kind: red-apple, at: [0.70, 0.14]}
      - {id: o3, kind: yellow-cup, at: [0.86, 0.31]}
      - {id: o4, kind: yellow-lemon, at: [0.88, 0.14]}
    actions:
      - {action: slide, object: o1, to: [0.74, -0.09]}
    sentences:
      - text: "Er, I just slid the box over, sorry."
        after: 0
        refer: {class: box, event: slide}
    command:
      text: "Point at it."
      action: point
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: point, targets: [o1]}
  - id: para-125
    seed: 3125
    light: 1.00
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.77, -0.26]}
      - {id: o2, kind: red-apple, at: [0.72, 0.31]}
      - {id: o3, kind: red-can, at: [0.84, -0.11]}
      - {id: o4, kind: green-cup, at: [0.83, 0.06]}
    actions:
      - {action: move-away-from, object: o1, to: [0.90, -0.26]}
      - {action: move-toward, object: o3, to: [0.68, -0.11]}
    sentences:
      - text: "I pulled the lemon towards me."
        after: 1
        refer: {kind: yellow-lemon, event: move-away-from}
    command:
      text: "Hand me this one."
      action: pick-up
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: pick-up, targets: [o1]}
  - id: para-126
    seed: 3126
    light: 1.12
    objects:
      - {id: o1, kind: green-cup, at: [0.90, -0.31], held: true}
      - {id: o2, kind: red-apple, at: [0.73, 0.11]}
      - {id: o3, kind: yellow-box, at: [0.66, -0.12]}
      - {id: o4, kind: green-lime, at: [0.72, -0.30]}
    actions:
      - {action: put-down, object: o1, to: [0.90, -0.31]}
    sentences:
      - text: "Oops, um, I put the glass down."
        after: 0
        refer: {class: cup, event: put-down}
    command:
      text: "Point at that one."
      action: point
      refer: {it: true}
      construction: [paraphrase, pronouns]
    expected: {action: point, targets: [o1]}
  # ---- noun-phrases ----
  - id: para-127
    seed: 3127
    light: 0.91
    objects:
      - {id: o1, kind: red-apple, at: [0.76, 0.13]}
      - {id: o2, kind: green-cup, at: [0.67, -0.29]}
      - {id: o3, kind: yellow-box, at: [0.69, 0.29]}
      - {id: o4, kind: green-lime, at: [0.77, -0.05]}
    actions:
      - {action: slide, object: o2, to: [0.67, -0.13]}
    command:
      text: "Pick up the red thing."
      action: pick-up
      refer: {colour: red}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o1]}
  - id: para-128
    seed: 3128
    light: 1.03
    objects:
      - {id: o1, kind: yellow-can, at: [0.81, -0.25]}
      - {id: o2, kind: red-cup, at: [0.88, 0.30]}
      - {id: o3, kind: green-apple, at: [0.67, 0.11]}
      - {id: o4, kind: green-box, at: [0.90, 0.06]}
    actions:
      - {action: move-toward, object: o2, to: [0.74, 0.31]}
    command:
      text: "Point at the yellow one."
      action: point
      refer: {colour: yellow}
      construction: [paraphrase, noun-phrases]
    expected: {action: point, targets: [o1]}
  - id: para-129
    seed: 3129
    light: 1.15
    objects:
      - {id: o1, kind: green-lime, at: [0.89, 0.23]}
      - {id: o2, kind: red-apple, at: [0.70, 0.12]}
      - {id: o3, kind: yellow-cup, at: [0.86, -0.11]}
      - {id: o4, kind: red-box, at: [0.67, -0.26]}
    actions:
      - {action: slide, object: o3, to: [0.86, 0.02]}
    command:
      text: "Hand me the small item."
      action: pick-up
      refer: {size: small}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o1]}
  - id: para-130
    seed: 3130
    light: 0.94
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.13]}
      - {id: o2, kind: green-cup, on: o1}
      - {id: o3, kind: red-cup, at: [0.83, 0.31]}
      - {id: o4, kind: yellow-lemon, at: [0.65, 0.30]}
    actions:
      - {action: slide, object: o4, to: [0.65, 0.16]}
    command:
      text: "Point at the cup resting on the box."
      action: point
      refer: {class: cup, on: box}
      construction: [paraphrase, noun-phrases]
    expected: {action: point, targets: [o2]}
  - id: para-131
    seed: 3131
    light: 1.06
    objects:
      - {id: o1, kind: green-box, at: [0.86, 0.11]}
      - {id: o2, kind: red-can, on: o1}
      - {id: o3, kind: yellow-can, at: [0.83, -0.16]}
      - {id: o4, kind: green-lime, at: [0.71, 0.04]}
    actions:
      - {action: slide, object: o4, to: [0.71, 0.18]}
    command:
      text: "Give me the can on top of the crate."
      action: pick-up
      refer: {class: can, on: box}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o2]}
  - id: para-132
    seed: 3132
    light: 0.85
    objects:
      - {id: o1, kind: red-cup, at: [0.68, 0.30]}
      - {id: o2, kind: green-lime, at: [0.77, -0.01]}
      - {id: o3, kind: yellow-lemon, at: [0.86, -0.22]}
      - {id: o4, kind: red-can, at: [0.67, -0.20]}
      - {id: o5, kind: green-box, at: [0.81, 0.17]}
    actions:
      - {action: move-toward, object: o2, to: [0.63, -0.00]}
    command:
      text: "Show me the large object."
      action: point
      refer: {size: large}
      construction: [paraphrase, noun-phrases]
    expected: {action: point, targets: [o1]}
  - id: para-133
    seed: 3133
    light: 0.97
    objects:
      - {id: o1, kind: red-apple, at: [0.70, 0.31]}
      - {id: o2, kind: green-lime, at: [0.72, 0.07]}
      - {id: o3, kind: yellow-lemon, at: [0.66, -0.25]}
      - {id: o4, kind: yellow-cup, at: [0.89, 0.26]}
      - {id: o5, kind: red-box, at: [0.87, -0.17]}
    actions:
      - {action: slide, object: o4, to: [0.89, 0.10]}
    command:
      text: "Clear away all the fruit."
      action: pack-up
      refer: {class: fruit, plural: true}
      construction: [paraphrase, noun-phrases]
    expected: {action: pack-up, targets: [o1, o2, o3]}
  - id: para-134
    seed: 3134
    light: 1.09
    objects:
      - {id: o1, kind: yellow-cup, at: [0.75, 0.13]}
      - {id: o2, kind: yellow-lemon, at: [0.84, 0.28]}
      - {id: o3, kind: red-can, at: [0.78, -0.03]}
      - {id: o4, kind: green-box, at: [0.77, -0.29]}
    actions:
      - {action: move-toward, object: o3, to: [0.63, -0.04]}
    command:
      text: "Pack up everything yellow."
      action: pack-up
      refer: {colour: yellow, plural: true}
      construction: [paraphrase, noun-phrases]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-135
    seed: 3135
    light: 0.88
    objects:
      - {id: o1, kind: red-cup, at: [0.87, -0.03]}
      - {id: o2, kind: red-can, at: [0.67, 0.27]}
      - {id: o3, kind: green-lime, at: [0.86, 0.29]}
      - {id: o4, kind: yellow-box, at: [0.85, -0.29]}
    actions:
      - {action: slide, object: o3, to: [0.86, 0.13]}
    command:
      text: "Grab the big red one."
      action: pick-up
      refer: {colour: red, size: large}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o1]}
  - id: para-136
    seed: 3136
    light: 1.00
    objects:
      - {id: o1, kind: red-can, at: [0.88, -0.11]}
      - {id: o2, kind: red-apple, at: [0.82, 0.17]}
      - {id: o3, kind: red-box, at: [0.73, -0.29]}
      - {id: o4, kind: green-cup, at: [0.76, 0.02]}
    actions:
      - {action: move-away-from, object: o4, to: [0.89, 0.02]}
    command:
      text: "Give me the tiny red item."
      action: pick-up
      refer: {colour: red, size: small}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o1]}
  - id: para-137
    seed: 3137
    light: 1.12
    objects:
      - {id: o1, kind: red-box, at: [0.77, -0.23]}
      - {id: o2, kind: red-cup, on: o1}
      - {id: o3, kind: green-cup, at: [0.67, 0.29]}
      - {id: o4, kind: yellow-lemon, at: [0.83, 0.30]}
    actions:
      - {action: slide, object: o4, to: [0.83, 0.14]}
    command:
      text: "Point at the mug that's on the table."
      action: point
      refer: {class: cup, on: table}
      construction: [paraphrase, noun-phrases]
    expected: {action: point, targets: [o3]}
  - id: para-138
    seed: 3138
    light: 0.91
    objects:
      - {id: o1, kind: red-can, at: [0.67, -0.11]}
      - {id: o2, kind: yellow-cup, at: [0.67, -0.28]}
      - {id: o3, kind: yellow-can, at: [0.65, 0.27]}
      - {id: o4, kind: red-cup, at: [0.77, 0.08]}
      - {id: o5, kind: green-lime, at: [0.81, -0.19]}
    actions:
      - {action: slide, object: o5, to: [0.81, -0.05]}
    command:
      text: "Pass me the red can and the yellow cup."
      action: pick-up
      refer: {and: [{kind: red-can}, {kind: yellow-cup}]}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o1, o2]}
  - id: para-139
    seed: 3139
    light: 1.03
    objects:
      - {id: o1, kind: red-box, at: [0.72, -0.15]}
      - {id: o2, kind: yellow-lemon, on: o1}
      - {id: o3, kind: red-apple, at: [0.69, 0.28]}
      - {id: o4, kind: green-cup, at: [0.85, 0.31]}
    actions:
      - {action: slide, object: o4, to: [0.85, 0.17]}
    command:
      text: "Show me the fruit on the table."
      action: point
      refer: {class: fruit, on: table}
      construction: [paraphrase, noun-phrases]
    expected: {action: point, targets: [o3]}
  - id: para-140
    seed: 3140
    light: 1.15
    objects:
      - {id: o1, kind: green-cup, at: [0.77, -0.11]}
      - {id: o2, kind: yellow-cup, at: [0.87, 0.17]}
      - {id: o3, kind: green-apple, at: [0.68, 0.18]}
      - {id: o4, kind: red-can, at: [0.78, -0.26]}
    actions:
      - {action: move-toward, object: o4, to: [0.63, -0.26]}
    command:
      text: "Point at a small green cup."
      action: point
      refer: {class: cup, colour: green, size: small}
      construction: [paraphrase, noun-phrases]
    expected: {action: point, targets: [o1]}
  - id: para-141
    seed: 3141
    light: 0.94
    objects:
      - {id: o1, kind: yellow-can, at: [0.75, -0.01]}
      - {id: o2, kind: yellow-box, at: [0.80, -0.29]}
      - {id: o3, kind: yellow-lemon, at: [0.83, 0.23]}
      - {id: o4, kind: red-cup, at: [0.90, 0.08]}
    actions:
      - {action: move-toward, object: o3, to: [0.68, 0.23]}
    command:
      text: "Lift both the can and the box."
      action: pick-up
      refer: {and: [{class: can}, {class: box}]}
      construction: [paraphrase, noun-phrases]
    expected: {action: pick-up, targets: [o1, o2]}
  # ---- fillers ----
  - id: para-142
    seed: 3142
    light: 1.06
    objects:
      - {id: o1, kind: yellow-cup, at: [0.68, 0.03]}
      - {id: o2, kind: red-apple, at: [0.67, -0.31]}
      - {id: o3, kind: green-box, at: [0.85, -0.18]}
      - {id: o4, kind: green-lime, at: [0.90, 0.00]}
    actions:
      - {action: slide, object: o4, to: [0.90, 0.14]}
    command:
      text: "Um, pick up the cup."
      action: pick-up
      refer: {class: cup}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
  - id: para-143
    seed: 3143
    light: 0.85
    objects:
      - {id: o1, kind: red-can, at: [0.69, -0.26]}
      - {id: o2, kind: green-apple, at: [0.86, 0.31]}
      - {id: o3, kind: yellow-cup, at: [0.88, -0.00]}
      - {id: o4, kind: yellow-box, at: [0.70, 0.22]}
    actions:
      - {action: move-toward, object: o3, to: [0.74, 0.00]}
    command:
      text: "Just grab the red one, thanks."
      action: pick-up
      refer: {colour: red}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
  - id: para-144
    seed: 3144
    light: 0.97
    objects:
      - {id: o1, kind: yellow-lemon, at: [0.85, 0.20]}
      - {id: o2, kind: green-lime, at: [0.85, -0.17]}
      - {id: o3, kind: red-apple, at: [0.75, -0.31]}
      - {id: o4, kind: green-cup, at: [0.66, 0.16]}
    actions:
      - {action: slide, object: o4, to: [0.65, 0.02]}
    command:
      text: "Uh, could you point at the lemon?"
      action: point
      refer: {kind: yellow-lemon}
      construction: [paraphrase, fillers]
    expected: {action: point, targets: [o1]}
  - id: para-145
    seed: 3145
    light: 1.09
    objects:
      - {id: o1, kind: red-can, at: [0.69, 0.01]}
      - {id: o2, kind: yellow-can, at: [0.65, -0.29]}
      - {id: o3, kind: green-apple, at: [0.80, 0.23]}
      - {id: o4, kind: red-box, at: [0.88, -0.19]}
    actions:
      - {action: slide, object: o3, to: [0.80, 0.09]}
    command:
      text: "Er, pack up the tins, please."
      action: pack-up
      refer: {class: can, plural: true}
      construction: [paraphrase, fillers]
    expected: {action: pack-up, targets: [o1, o2]}
  - id: para-146
    seed: 3146
    light: 0.88
    objects:
      - {id: o1, kind: green-box, at: [0.80, 0.03]}
      - {id: o2, kind: yellow-box, at: [0.70, -0.19]}
      - {id: o3, kind: green-cup, at: [0.86, -0.31]}
      - {id: o4, kind: red-apple, at: [0.67, 0.26]}
    actions:
      - {action: move-away-from, object: o4, to: [0.81, 0.26]}
    command:
      text: "Hmm, show me the green box."
      action: point
      refer: {class: box, colour: green}
      construction: [paraphrase, fillers]
    expected: {action: point, targets: [o1]}
  - id: para-147
    seed: 3147
    light: 1.00
    objects:
      - {id: o1, kind: green-lime, at: [0.64, 0.01]}
      - {id: o2, kind: yellow-lemon, at: [0.86, -0.20]}
      - {id: o3, kind: red-cup, at: [0.86, 0.03]}
      - {id: o4, kind: yellow-can, at: [0.72, 0.29]}
    actions:
      - {action: slide, object: o3, to: [0.86, 0.18]}
    command:
      text: "Actually, grab the lime instead."
      action: pick-up
      refer: {kind: green-lime}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
  - id: para-148
    seed: 3148
    light: 1.12
    objects:
      - {id: o1, kind: red-box, at: [0.88, 0.11]}
      - {id: o2, kind: yellow-box, at: [0.72, -0.26]}
      - {id: o3, kind: green-lime, at: [0.87, -0.15]}
      - {id: o4, kind: yellow-cup, at: [0.65, 0.18]}
    actions:
      - {action: slide, object: o4, to: [0.65, 0.04]}
    command:
      text: "Um, so, pick up the big crate, I guess."
      action: pick-up
      refer: {class: box, size: large}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
  - id: para-149
    seed: 3149
    light: 0.91
    objects:
      - {id: o1, kind: red-can, at: [0.76, 0.19]}
      - {id: o2, kind: yellow-can, at: [0.68, 0.04]}
      - {id: o3, kind: yellow-lemon, at: [0.80, -0.30]}
      - {id: o4, kind: green-box, at: [0.87, -0.09]}
    actions:
      - {action: move-toward, object: o3, to: [0.67, -0.29]}
    command:
      text: "Grab the tiny tin, cheers."
      action: pick-up
      refer: {class: can, size: small}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
  - id: para-150
    seed: 3150
    light: 1.03
    objects:
      - {id: o1, kind: yellow-can, at: [0.76, -0.28]}
      - {id: o2, kind: red-can, at: [0.72, -0.10]}
      - {id: o3, kind: green-cup, at: [0.84, 0.10]}
      - {id: o4, kind: red-apple, at: [0.67, 0.07]}
    actions:
      - {action: slide, object: o3, to: [0.84, -0.04]}
    command:
      text: "Hmm, let's see, point at the big can."
      action: point
      refer: {class: can, size: large}
      construction: [paraphrase, fillers]
    expected: {action: point, targets: [o1]}
  - id: para-151
    seed: 3151
    light: 1.15
    objects:
      - {id: o1, kind: red-cup, at: [0.89, 0.09]}
      - {id: o2, kind: yellow-cup, at: [0.89, -0.14]}
      - {id: o3, kind: green-apple, at: [0.73, -0.18]}
      - {id: o4, kind: yellow-box, at: [0.76, 0.30]}
    actions:
      - {action: slide, object: o3, to: [0.72, -0.03]}
    command:
      text: "Um, pack up the red mug, thank you."
      action: pack-up
      refer: {class: cup, colour: red}
      construction: [paraphrase, fillers]
    expected: {action: pack-up, targets: [o1]}
  - id: para-152
    seed: 3152
    light: 0.94
    objects:
      - {id: o1, kind: red-cup, at: [0.76, 0.10]}
      - {id: o2, kind: green-cup, at: [0.69, -0.23]}
      - {id: o3, kind: yellow-lemon, at: [0.74, 0.30]}
      - {id: o4, kind: red-can, at: [0.85, -0.13]}
    actions:
      - {action: move-away-from, object: o3, to: [0.89, 0.29]}
    command:
      text: "Er, pick the big mug up, would you."
      action: pick-up
      refer: {class: cup, size: large}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
  - id: para-153
    seed: 3153
    light: 1.06
    objects:
      - {id: o1, kind: green-cup, at: [0.71, 0.26]}
      - {id: o2, kind: yellow-cup, at: [0.87, 0.17]}
      - {id: o3, kind: red-box, at: [0.79, -0.20]}
      - {id: o4, kind: green-lime, at: [0.65, -0.03]}
    actions:
      - {action: slide, object: o4, to: [0.65, 0.11]}
    command:
      text: "Well um, pack up the tiny glass, thanks a lot."
      action: pack-up
      refer: {class: cup, size: small}
      construction: [paraphrase, fillers]
    expected: {action: pack-up, targets: [o1]}
  - id: para-154
    seed: 3154
    light: 0.85
    objects:
      - {id: o1, kind: red-apple, at: [0.90, -0.12]}
      - {id: o2, kind: green-lime, at: [0.78, -0.01]}
      - {id: o3, kind: yellow-cup, at: [0.67, 0.19]}
      - {id: o4, kind: red-can, at: [0.68, -0.29]}
    actions:
      - {action: slide, object: o3, to: [0.66, 0.05]}
    sentences:
      - text: "Hmm, the apple is my lunch, I guess."
        before: 0
        fact: lunch
        refer: {kind: red-apple}
    command:
      text: "Could you put my lunch away?"
      action: pack-up
      refer: {fact: lunch}
      construction: [paraphrase, fillers]
    expected: {action: pack-up, targets: [o1]}
  - id: para-155
    seed: 3155
    light: 0.97
    objects:
      - {id: o1, kind: red-cup, at: [0.73, 0.26]}
      - {id: o2, kind: yellow-lemon, at: [0.79, -0.16]}
      - {id: o3, kind: green-box, at: [0.70, 0.02]}
      - {id: o4, kind: red-apple, at: [0.90, 0.27]}
    actions:
      - {action: move-toward, object: o2, to: [0.65, -0.16]}
    sentences:
      - text: "Er, the mug belongs to me, actually."
        before: 0
        fact: mine
        refer: {class: cup}
    command:
      text: "Hand me my cup."
      action: pick-up
      refer: {class: cup, fact: mine}
      construction: [paraphrase, fillers]
    expected: {action: pick-up, targets: [o1]}
