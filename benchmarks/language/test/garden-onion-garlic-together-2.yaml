id: garden-onion-garlic-together-2
category: multiple
tags: [garden-onion-garlic-together]
scene: ../scenes/garden.yaml
instruction: group the onion and the garlic together
expect:
- all:
  - [together, onion, garlic]
