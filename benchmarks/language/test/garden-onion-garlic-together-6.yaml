id: garden-onion-garlic-together-6
category: multiple
tags: [garden-onion-garlic-together]
scene: ../scenes/garden.yaml
instruction: the onion and the garlic should be together
expect:
- all:
  - [together, onion, garlic]
