id: office-06
scene: scenes/home_office.yaml
category: relation-ref
instruction: "put the pen next to the black mug in the tray"
expect:
  - all: [["on", pen_1, pen_tray]]
why: "blue pen is ~4 cm from the black mug; the red and black pens are ~13 cm away"
