id: phys-flat-07
category: flat
tags: ["off", paper]
scene: scenes/study_desk.yaml
instruction: take the crayons off the paper and put them next to the mug
expect:
  - all: [["off", crayons, paper], [beside, crayons, mug]]
