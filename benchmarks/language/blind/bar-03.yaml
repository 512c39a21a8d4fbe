id: bar-03
scene: scenes/bar_counter.yaml
category: position-ref
instruction: "the tumbler at the front goes on the left coaster"
expect:
  - all: [["on", tumbler_2, coaster_1]]
why: "front tumbler = clear one (y -0.05); left coaster = coaster_1"
