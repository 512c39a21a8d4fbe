id: kids-12
scene: scenes/kids_play_table.yaml
category: verb
instruction: "the teddy's gonna get juice all over him 😅 keep the juice box away from him"
expect:
  - all: [[far_from, juice_box, teddy_bear]]
why: "\"him\" = the teddy; move the juice box, not the bear"
tags: [pronoun, emoji, chatty]
