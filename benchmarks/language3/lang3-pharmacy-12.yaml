id: lang3-pharmacy-12
scene: scenes/pharmacy.yaml
instruction: line up the three pill bottles by height, tallest on the left
expect:
- all: [[left_of, bottle_2, bottle_1], [left_of, bottle_1, bottle_3]]
category: line_up
tags: [line_up, comparative]
