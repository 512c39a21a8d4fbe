id: lang3-picnic-13
scene: scenes/picnic.yaml
instruction: clear the plate, put whatever's on it next to the basket
expect:
- all: [['off', sandwich, plate], [beside, sandwich, basket]]
category: clear
tags: [clear]
