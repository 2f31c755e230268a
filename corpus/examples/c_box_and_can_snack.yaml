# Paper Fig. 2(c): "The box and the can are my snack." "Pack up my snack."
# An aggregate fact over two objects; the command becomes two pack-up actions.
# `make demo` renders this one (one 3 s clip, about 60 frames).
episodes:
  - id: example-c
    seed: 3
    objects:
      - {id: o1, kind: red-box, at: [0.82, -0.14]}
      - {id: o2, kind: red-can, at: [0.70, 0.12]}
      - {id: o3, kind: red-apple, at: [0.88, 0.22]}
      - {id: o4, kind: yellow-cup, at: [0.66, -0.32]}
      - {id: o5, kind: green-lime, at: [0.68, 0.30]}
    actions:
      - {action: move-toward, object: o3, to: [0.72, 0.26]}
    sentences:
      - text: "The box and the can are my snack."
        after: 0
        fact: snack
        refer: {and: [{class: box}, {class: can}]}
        construction: [aggregate]
    command:
      text: "Pack up my snack."
      action: pack-up
      refer: {fact: snack, plural: true}
      construction: [aggregate, fact-lookup]
    expected: {action: pack-up, targets: [o1, o2]}
