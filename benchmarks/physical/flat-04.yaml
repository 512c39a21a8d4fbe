id: phys-flat-04
category: flat
tags: [shared-support, card]
scene: scenes/study_desk.yaml
instruction: put the glasses case on the book next to the card
why: the case must rest on the book without covering the card lying on it
expect:
  - all: [["on", glasses_case, book], [beside, glasses_case, card]]
