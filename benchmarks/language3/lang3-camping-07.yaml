id: lang3-camping-07
scene: scenes/camping.yaml
instruction: stick the green mug in front of the lantern
expect:
- all: [[in_front_of, mug_1, lantern]]
category: attribute
tags: [color]
