id: lang3-pharmacy-06
scene: scenes/pharmacy.yaml
instruction: put the blister packs in the basket
expect:
- all: [['on', blister_1, basket], ['on', blister_2, basket]]
category: plural
tags: [plural]
