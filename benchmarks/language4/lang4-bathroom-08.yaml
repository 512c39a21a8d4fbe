id: lang4-bathroom-08
scene: scenes/bathroom_counter.yaml
instruction: "line up the bottles and the toothpaste by height, tallest on the left"
expect:
  - all: [["left_of", "bottle_2", "bottle_1"], ["left_of", "bottle_1", "toothpaste"]]
why: "heights 22 cm, 15 cm, 3.5 cm; the lotion comes off the tray"
category: line-up
tags: [line-by-size, plural]
