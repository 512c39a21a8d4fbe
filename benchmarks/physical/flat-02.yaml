id: phys-flat-02
category: flat
tags: [paper, sheet-to-sheet]
scene: scenes/study_desk.yaml
instruction: put the crayons on the drawing
why: the crayons start on a 1 mm sheet of paper and go onto another sheet
expect:
  - all: [["on", crayons, drawing]]
