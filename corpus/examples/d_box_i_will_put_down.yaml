# Paper Fig. 2(d): "The box I will put down is my snack." "Pick it up."
# Said before the action: the referent is only known once the person has acted;
# "it" then resolves to the snack.
episodes:
  - id: example-d
    seed: 4
    objects:
      - {id: o1, kind: red-box, at: [0.84, 0.16]}
      - {id: o2, kind: yellow-box, at: [0.70, -0.16], held: true}
      - {id: o3, kind: green-cup, at: [0.66, 0.30]}
      - {id: o4, kind: red-apple, at: [0.90, -0.28]}
    actions:
      - {action: put-down, object: o2, to: [0.70, -0.18]}
      - {action: slide, object: o3, to: [0.66, 0.14]}
    sentences:
      - text: "The box I will put down is my snack."
        before: 0
        fact: snack
        refer: {class: box, event: put-down, tense: future}
        construction: [future-event]
    command:
      text: "Pick it up."
      action: pick-up
      refer: {it: true}
      construction: [pronoun, future-event]
    expected: {action: pick-up, targets: [o2]}
