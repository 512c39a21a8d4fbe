id: bar-12
scene: scenes/bar_counter.yaml
category: position-ref
instruction: "put the tumbler at the back on the right coaster"
expect:
  - all: [["on", tumbler_1, coaster_2]]
