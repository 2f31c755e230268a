# Paper Fig. 2(b): "Lift the box that I put down."  Two boxes; the person puts one down.
episodes:
  - id: example-b
    seed: 2
    objects:
      - {id: o1, kind: red-box, at: [0.82, -0.15]}
      - {id: o2, kind: yellow-box, at: [0.72, 0.18], held: true}
      - {id: o3, kind: red-cup, at: [0.66, -0.32]}
      - {id: o4, kind: green-lime, at: [0.90, 0.22]}
    actions:
      - {action: put-down, object: o2, to: [0.70, 0.16]}
    command:
      text: "Lift the box that I put down."
      action: pick-up
      refer: {class: box, event: put-down}
      construction: [past-event]
    expected: {action: pick-up, targets: [o2]}
