id: garden-onion-garlic-together-3
category: multiple
tags: [garden-onion-garlic-together]
scene: ../scenes/garden.yaml
instruction: could you put the garlic together with the onion
expect:
- all:
  - [together, onion, garlic]
