id: lang3-picnic-09
scene: scenes/picnic.yaml
instruction: uh put the bananna on the plate next to the sandwich
expect:
- all: [['on', banana, plate], [beside, banana, sandwich]]
category: typo
tags: [typo, 'on']
