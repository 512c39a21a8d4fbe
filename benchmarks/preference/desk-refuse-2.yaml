id: desk-refuse-2
category: refusal
scene: scenes/desk_messy_1.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: set the desk up like on friday
expect_refusal: true
expect: []
why: friday = 2026-12-18; the desk memories are from 12-14, 12-17, 12-19 and 12-20, none from friday
tags: [desk]
