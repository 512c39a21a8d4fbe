id: bar-02
scene: scenes/bar_counter.yaml
category: colour
instruction: "Drop the lime into the blue tumbler 🍋"
expect:
  - all: [["on", lime, tumbler_1]]
tags: [emoji, container]
