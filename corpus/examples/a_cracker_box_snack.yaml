# Paper Fig. 2(a): "The cracker box on the table is my snack." "Pick up my snack."
# Two boxes; the gelatin box stands on the cracker box, so only one box is on the table.
episodes:
  - id: example-a
    seed: 1
    objects:
      - {id: o1, kind: red-box, at: [0.80, -0.12]}
      - {id: o2, kind: yellow-box, on: o1}
      - {id: o3, kind: red-apple, at: [0.68, 0.22]}
      - {id: o4, kind: green-cup, at: [0.90, 0.20]}
      - {id: o5, kind: yellow-lemon, at: [0.66, -0.30]}
    actions:
      - {action: slide, object: o4, to: [0.90, 0.04]}
    sentences:
      - text: "The cracker box on the table is my snack."
        after: 0
        fact: snack
        refer: {kind: red-box, on: table}
        construction: [relation]
    command:
      text: "Pick up my snack."
      action: pick-up
      refer: {fact: snack}
      construction: [fact-lookup]
    expected: {action: pick-up, targets: [o1]}
