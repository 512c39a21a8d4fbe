id: kids-02
scene: scenes/kids_play_table.yaml
category: category
instruction: "tidy the toys into the toy box, but leave the play-doh and the crayons out"
expect:
  - all: [["on", block, toy_box], ["on", toy_car, toy_box], ["on", teddy_bear, toy_box], ["on", rubber_duck, toy_box]]
why: "toys = the three blocks, the car, the teddy and the duck; play-doh and crayons explicitly excluded; cup/juice box are not toys"
tags: [verb, plural, exclusion]
