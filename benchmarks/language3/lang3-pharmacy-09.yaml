id: lang3-pharmacy-09
scene: scenes/pharmacy.yaml
instruction: move the hand sanitiser to the left of the thermometer
expect:
- all: [[left_of, sanitizer, thermometer]]
category: position
tags: [spelling]
