id: phys-flat-08
category: flat
tags: [shared-support, coaster, tray]
scene: scenes/study_desk.yaml
instruction: put the glasses case on the tray beside the coaster
expect:
  - all: [["on", glasses_case, tray], [beside, glasses_case, coaster]]
