id: garden-onion-garlic-together-1
category: multiple
tags: [garden-onion-garlic-together]
scene: ../scenes/garden.yaml
instruction: put the onion and the garlic together
expect:
- all:
  - [together, onion, garlic]
