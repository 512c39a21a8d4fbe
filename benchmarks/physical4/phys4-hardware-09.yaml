id: phys4-hardware-09
scene: scenes/hardware.yaml
instruction: 'put the box of wall plugs on the mat, moving whatever is in the way'
expect:
  - all: [['on', plug_box, counter_mat]]
may_move: [nail_box, filler_tub, stain_tin]
why: 'the plug box has the nail box 6 mm to its left, the wood filler tub 6 mm in front and the wood stain tin 6 mm behind: no finger room on either closing axis, a neighbour has to move first'
category: make-room
tags: [tight, make-room, boxed-in]
