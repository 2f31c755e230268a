# Paper Fig. 2(e): "The fruit on the table is mine." "The green fruit is mine." "Point at my fruit."
# Two partial statements fuse: fruit on the table = {lime, red apple}; green fruit =
# {lime, green apple (on the box, not on the table)}; together: the lime.
episodes:
  - id: example-e
    seed: 5
    objects:
      - {id: o1, kind: red-box, at: [0.82, -0.15]}
      - {id: o2, kind: green-apple, on: o1}
      - {id: o3, kind: green-lime, at: [0.68, 0.20]}
      - {id: o4, kind: red-apple, at: [0.88, 0.22]}
      - {id: o5, kind: yellow-cup, at: [0.66, -0.34]}
    actions:
      - {action: slide, object: o5, to: [0.66, -0.18]}
    sentences:
      - text: "The fruit on the table is mine."
        after: 0
        fact: mine
        refer: {class: fruit, on: table}
        construction: [relation]
      - text: "The green fruit is mine."
        after: 0
        t: 3.6
        fact: mine
        refer: {class: fruit, colour: green}
    command:
      text: "Point at my fruit."
      action: point
      refer: {fact: mine, class: fruit}
      construction: [fact-lookup, fusion]
    expected: {action: point, targets: [o3]}
