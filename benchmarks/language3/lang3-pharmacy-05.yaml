id: lang3-pharmacy-05
scene: scenes/pharmacy.yaml
instruction: put the syringe and the thermometer in the basket
expect:
- all: [['on', syringe, basket], ['on', thermometer, basket]]
category: plural
tags: [container]
