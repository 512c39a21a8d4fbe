id: lang3-pharmacy-07
scene: scenes/pharmacy.yaml
instruction: take the blister pack on the left off the tray and put it next to the receipt
expect:
- all: [['off', blister_1, tray], [beside, blister_1, receipt]]
category: position
tags: [left]
