id: bar-06
scene: scenes/bar_counter.yaml
category: comparison
instruction: "grab the tallest glass and set it on the tray"
expect:
  - all: [["on", wine_glass, tray]]
why: "glasses: wine glass 20 cm, pint glass 15 cm, tumblers 9 cm"
