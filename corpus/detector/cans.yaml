# Extra detector-training scenes with cans (the built-in corpus has none).
# tgg train detector reads these beside recordings/corpus; build with
#   tgg corpus build --spec corpus/detector/cans.yaml -o recordings/detector-cans
# 24 one-clip episodes: the red (small) and yellow (large) can at varied places,
# always beside a cup (open cylinder) and fruit or boxes, some standing on a box,
# the hand sliding, lifting, carrying or putting down a can (occlusion) or acting
# on the cup beside it.  Written by a generator script; edit freely.
episodes:
- id: can01
  seed: 100
  light: 1.09
  objects:
  - id: o1
    kind: red-can
    at: [0.864, -0.253]
  - id: o2
    kind: yellow-can
    at: [0.76, -0.088]
  - id: o3
    kind: red-cup
    at: [0.907, 0.098]
  - id: o4
    kind: yellow-cup
    at: [0.64, 0.223]
  - id: o5
    kind: red-box
    at: [0.627, -0.302]
  - id: o6
    kind: red-apple
    at: [0.9, 0.326]
  actions:
  - {action: slide, object: o1}
  command:
    text: Point at the red can.
    action: point
    refer: {class: can, colour: red}
  expected:
    action: point
    targets: [o1]
- id: can02
  seed: 101
  light: 0.98
  objects:
  - id: o1
    kind: yellow-can
    at: [0.763, -0.078]
  - id: o2
    kind: green-cup
    at: [0.914, 0.283]
  - id: o3
    kind: red-apple
    at: [0.785, 0.09]
  - id: o4
    kind: yellow-box
    at: [0.887, -0.25]
  - id: o5
    kind: red-box
    at: [0.666, 0.297]
  actions:
  - {action: pick-up, object: o1}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can03
  seed: 102
  light: 1.1
  objects:
  - id: o1
    kind: red-can
    at: [0.737, 0.331]
    held: true
  - id: o2
    kind: yellow-cup
    at: [0.817, -0.257]
  - id: o3
    kind: red-apple
    at: [0.802, 0.127]
  - id: o4
    kind: green-box
    at: [0.624, -0.031]
  actions:
  - action: put-down
    object: o1
    to: [0.737, 0.331]
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can04
  seed: 103
  light: 1.09
  objects:
  - id: o1
    kind: yellow-can
    at: [0.654, 0.338]
  - id: o2
    kind: red-can
    at: [0.893, -0.147]
  - id: o3
    kind: red-cup
    at: [0.93, 0.113]
  - id: o4
    kind: green-apple
    at: [0.898, -0.32]
  - id: o5
    kind: green-lime
    at: [0.695, -0.243]
  - id: o6
    kind: green-cup
    at: [0.636, 0.072]
  actions:
  - {action: move-toward, object: o3}
  command:
    text: Point at the yellow can.
    action: point
    refer: {class: can, colour: yellow}
  expected:
    action: point
    targets: [o1]
- id: can05
  seed: 104
  light: 0.87
  objects:
  - id: o1
    kind: red-can
    at: [0.836, 0.23]
  - id: o2
    kind: green-cup
    at: [0.632, -0.203]
  - id: o3
    kind: yellow-cup
    at: [0.659, 0.003]
  - id: o4
    kind: yellow-box
    at: [0.884, -0.234]
  - id: o5
    kind: yellow-lemon
    at: [0.924, 0.076]
  actions:
  - {action: move-away-from, object: o1}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can06
  seed: 105
  light: 1.08
  objects:
  - {id: o1, kind: yellow-can, 'on': o4}
  - id: o2
    kind: yellow-cup
    at: [0.924, -0.028]
  - id: o3
    kind: yellow-box
    at: [0.799, 0.136]
  - id: o4
    kind: green-box
    at: [0.917, 0.337]
  actions:
  - {action: slide, object: o4}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can07
  seed: 106
  light: 1.15
  objects:
  - id: o1
    kind: yellow-can
    at: [0.783, -0.229]
  - id: o2
    kind: red-can
    at: [0.671, 0.229]
  - id: o3
    kind: red-cup
    at: [0.927, 0.038]
  - id: o4
    kind: yellow-lemon
    at: [0.88, 0.333]
  - id: o5
    kind: yellow-box
    at: [0.664, -0.035]
  - id: o6
    kind: green-box
    at: [0.621, -0.329]
  actions:
  - {action: slide, object: o1}
  command:
    text: Point at the yellow can.
    action: point
    refer: {class: can, colour: yellow}
  expected:
    action: point
    targets: [o1]
- id: can08
  seed: 107
  light: 0.98
  objects:
  - id: o1
    kind: yellow-can
    at: [0.813, -0.154]
  - id: o2
    kind: green-cup
    at: [0.636, 0.064]
  - id: o3
    kind: yellow-box
    at: [0.879, -0.328]
  - id: o4
    kind: red-cup
    at: [0.809, 0.036]
  - id: o5
    kind: red-box
    at: [0.855, 0.329]
  actions:
  - {action: pick-up, object: o2}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can09
  seed: 108
  light: 1.09
  objects:
  - id: o1
    kind: red-can
    at: [0.896, -0.071]
    held: true
  - id: o2
    kind: yellow-cup
    at: [0.832, -0.238]
  - id: o3
    kind: yellow-lemon
    at: [0.682, 0.244]
  - id: o4
    kind: green-box
    at: [0.9, 0.249]
  actions:
  - action: put-down
    object: o1
    to: [0.896, -0.071]
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can10
  seed: 109
  light: 0.93
  objects:
  - id: o1
    kind: yellow-can
    at: [0.895, -0.072]
  - id: o2
    kind: red-can
    at: [0.719, 0.074]
  - id: o3
    kind: red-cup
    at: [0.807, 0.296]
  - id: o4
    kind: green-apple
    at: [0.765, -0.206]
  - id: o5
    kind: yellow-lemon
    at: [0.915, -0.291]
  - id: o6
    kind: yellow-box
    at: [0.621, 0.335]
  actions:
  - {action: move-toward, object: o1}
  command:
    text: Point at the yellow can.
    action: point
    refer: {class: can, colour: yellow}
  expected:
    action: point
    targets: [o1]
- id: can11
  seed: 110
  light: 1.03
  objects:
  - id: o1
    kind: red-can
    at: [0.719, 0.154]
  - id: o2
    kind: green-cup
    at: [0.806, -0.019]
  - id: o3
    kind: yellow-box
    at: [0.882, -0.313]
  - id: o4
    kind: green-apple
    at: [0.852, 0.334]
  - id: o5
    kind: red-box
    at: [0.638, -0.194]
  actions:
  - {action: move-away-from, object: o1}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can12
  seed: 111
  light: 1.04
  objects:
  - id: o1
    kind: yellow-can
    at: [0.662, 0.245]
  - id: o2
    kind: yellow-cup
    at: [0.719, -0.095]
  - id: o3
    kind: yellow-box
    at: [0.908, -0.272]
  - id: o4
    kind: red-cup
    at: [0.653, -0.262]
  actions:
  - {action: slide, object: o4}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can13
  seed: 112
  light: 0.97
  objects:
  - id: o1
    kind: yellow-can
    at: [0.72, 0.305]
  - id: o2
    kind: red-can
    at: [0.775, -0.004]
  - id: o3
    kind: red-cup
    at: [0.921, -0.081]
  - id: o4
    kind: yellow-cup
    at: [0.66, -0.122]
  - id: o5
    kind: yellow-box
    at: [0.907, 0.294]
  actions:
  - {action: slide, object: o1}
  command:
    text: Point at the yellow can.
    action: point
    refer: {class: can, colour: yellow}
  expected:
    action: point
    targets: [o1]
- id: can14
  seed: 113
  light: 0.97
  objects:
  - {id: o1, kind: yellow-can, 'on': o4}
  - id: o2
    kind: green-cup
    at: [0.649, -0.227]
  - id: o3
    kind: yellow-box
    at: [0.876, 0.291]
  - id: o4
    kind: green-box
    at: [0.636, 0.303]
  actions:
  - {action: pick-up, object: o1}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can15
  seed: 114
  light: 1.11
  objects:
  - id: o1
    kind: red-can
    at: [0.628, 0.166]
    held: true
  - id: o2
    kind: yellow-cup
    at: [0.884, -0.002]
  - id: o3
    kind: red-cup
    at: [0.764, -0.336]
  - id: o4
    kind: green-lime
    at: [0.795, -0.156]
  - id: o5
    kind: yellow-lemon
    at: [0.919, 0.315]
  actions:
  - action: put-down
    object: o1
    to: [0.628, 0.166]
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can16
  seed: 115
  light: 0.98
  objects:
  - id: o1
    kind: yellow-can
    at: [0.808, -0.051]
  - id: o2
    kind: red-can
    at: [0.657, 0.2]
  - id: o3
    kind: red-cup
    at: [0.627, 0.014]
  - id: o4
    kind: green-box
    at: [0.663, -0.212]
  - id: o5
    kind: green-apple
    at: [0.871, 0.323]
  - id: o6
    kind: yellow-cup
    at: [0.89, 0.091]
  actions:
  - {action: move-toward, object: o3}
  command:
    text: Point at the yellow can.
    action: point
    refer: {class: can, colour: yellow}
  expected:
    action: point
    targets: [o1]
- id: can17
  seed: 116
  light: 0.94
  objects:
  - id: o1
    kind: red-can
    at: [0.634, 0.296]
  - id: o2
    kind: green-cup
    at: [0.88, -0.26]
  - id: o3
    kind: yellow-lemon
    at: [0.668, 0.024]
  - id: o4
    kind: red-cup
    at: [0.904, 0.046]
  - id: o5
    kind: green-lime
    at: [0.716, -0.211]
  actions:
  - {action: move-away-from, object: o1}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can18
  seed: 117
  light: 1.14
  objects:
  - id: o1
    kind: yellow-can
    at: [0.923, 0.233]
  - id: o2
    kind: yellow-cup
    at: [0.912, -0.254]
  - id: o3
    kind: green-box
    at: [0.867, 0.031]
  - id: o4
    kind: red-box
    at: [0.644, 0.19]
  - id: o5
    kind: yellow-box
    at: [0.669, -0.2]
  actions:
  - {action: slide, object: o5}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can19
  seed: 118
  light: 0.95
  objects:
  - id: o1
    kind: yellow-can
    at: [0.668, -0.297]
  - id: o2
    kind: red-can
    at: [0.68, 0.047]
  - id: o3
    kind: red-cup
    at: [0.903, 0.025]
  - id: o4
    kind: green-cup
    at: [0.814, -0.203]
  - id: o5
    kind: yellow-box
    at: [0.888, 0.305]
  actions:
  - {action: slide, object: o1}
  command:
    text: Point at the yellow can.
    action: point
    refer: {class: can, colour: yellow}
  expected:
    action: point
    targets: [o1]
- id: can20
  seed: 119
  light: 1.12
  objects:
  - id: o1
    kind: yellow-can
    at: [0.677, -0.122]
  - id: o2
    kind: green-cup
    at: [0.822, 0.118]
  - id: o3
    kind: red-apple
    at: [0.844, -0.225]
  - id: o4
    kind: yellow-box
    at: [0.755, 0.336]
  - id: o5
    kind: green-lime
    at: [0.924, -0.021]
  actions:
  - {action: pick-up, object: o2}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can21
  seed: 120
  light: 1.07
  objects:
  - id: o1
    kind: red-can
    at: [0.818, 0.242]
    held: true
  - id: o2
    kind: yellow-cup
    at: [0.816, -0.104]
  - id: o3
    kind: green-lime
    at: [0.851, -0.251]
  - id: o4
    kind: green-cup
    at: [0.682, 0.086]
  actions:
  - action: put-down
    object: o1
    to: [0.818, 0.242]
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can22
  seed: 121
  light: 1.02
  objects:
  - {id: o1, kind: red-can, 'on': o5}
  - id: o2
    kind: yellow-can
    at: [0.674, -0.097]
  - id: o3
    kind: red-cup
    at: [0.768, -0.24]
  - id: o4
    kind: green-lime
    at: [0.857, 0.292]
  - id: o5
    kind: green-box
    at: [0.911, -0.106]
  actions:
  - {action: move-toward, object: o1}
  command:
    text: Point at the red can.
    action: point
    refer: {class: can, colour: red}
  expected:
    action: point
    targets: [o1]
- id: can23
  seed: 122
  light: 0.94
  objects:
  - id: o1
    kind: red-can
    at: [0.879, 0.123]
  - id: o2
    kind: green-cup
    at: [0.679, -0.221]
  - id: o3
    kind: red-cup
    at: [0.872, -0.16]
  - id: o4
    kind: green-apple
    at: [0.753, -0.046]
  - id: o5
    kind: red-box
    at: [0.636, 0.25]
  actions:
  - {action: move-away-from, object: o1}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
- id: can24
  seed: 123
  light: 1.13
  objects:
  - id: o1
    kind: yellow-can
    at: [0.892, 0.019]
  - id: o2
    kind: yellow-cup
    at: [0.851, 0.218]
  - id: o3
    kind: green-apple
    at: [0.852, -0.144]
  - id: o4
    kind: red-box
    at: [0.63, -0.07]
  actions:
  - {action: slide, object: o4}
  command:
    text: Point at the can.
    action: point
    refer: {class: can}
  expected:
    action: point
    targets: [o1]
