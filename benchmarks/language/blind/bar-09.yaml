id: bar-09
scene: scenes/bar_counter.yaml
category: pronoun
instruction: "Put one of the cans on the left coaster and the other on the right one."
expect:
  - any:
      - [["on", soda_can, coaster_1], ["on", tonic_can, coaster_2]]
      - [["on", tonic_can, coaster_1], ["on", soda_can, coaster_2]]
why: "either can may go left; \"the other\" is then the remaining can, \"the right one\" = right coaster"
