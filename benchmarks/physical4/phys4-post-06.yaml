id: phys4-post-06
scene: scenes/post.yaml
instruction: take the stamp roll off the tray and put it next to the tape dispenser
expect:
  - all: [['off', stamp_roll, mail_tray], [beside, stamp_roll, tape_dispenser]]
category: move
tags: [move, support]
