id: phys-flat-06
category: flat
tags: [shared-support, phone]
scene: scenes/study_desk.yaml
instruction: put the eraser on the notebook
why: the phone covers the back half of the notebook; the eraser must go on the free front half
expect:
  - all: [["on", eraser, notebook]]
