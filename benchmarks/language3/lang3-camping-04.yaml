id: lang3-camping-04
scene: scenes/camping.yaml
instruction: keep the matches far from the stove
expect:
- all: [[far_from, matches, stove]]
category: keep_away
tags: [keep_away]
