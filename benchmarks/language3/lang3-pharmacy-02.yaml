id: lang3-pharmacy-02
scene: scenes/pharmacy.yaml
instruction: put the red medicine box in the basket
expect:
- all: [['on', med_red, basket]]
may_move: [med_left, med_right, med_front, med_back]
why: the red box is boxed in by four others 3 mm away
category: make_room
tags: [boxed_in, color]
