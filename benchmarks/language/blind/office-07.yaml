id: office-07
scene: scenes/home_office.yaml
category: comparison
instruction: "move the mug that is closer to the laptop onto the mouse pad"
expect:
  - all: [["on", mug_1, mouse_pad]]
why: "white mug ~2 cm from the laptop, black ~12 cm"
