id: office-04
scene: scenes/home_office.yaml
category: position-ref
instruction: "put the rightmost pen next to the tape dispenser"
expect:
  - all: [[beside, pen_3, tape_dispenser]]
why: "pens from left: black (x -0.16), blue (-0.05), red (0.30)"
