id: lang3-pharmacy-04
scene: scenes/pharmacy.yaml
instruction: put the taller orange bottle in the basket
expect:
- all: [['on', bottle_1, basket]]
why: orange bottles 8 cm vs 6.5 cm tall (ratio 1.23)
category: comparative
tags: [taller, color]
