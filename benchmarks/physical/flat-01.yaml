id: phys-flat-01
category: flat
tags: [support-on-support, coaster]
scene: scenes/study_desk.yaml
instruction: put the mug on the coaster
why: the coaster itself lies on the tray, so the mug ends up 25 mm above the table
expect:
  - all: [["on", mug, coaster]]
