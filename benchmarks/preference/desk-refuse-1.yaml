id: desk-refuse-1
category: refusal
scene: scenes/desk_messy_3.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: put the stapler where it belongs
expect_refusal: true
expect: []
why: 'the stapler is in no remembered arrangement and no similar object is: there is no place it belongs'
tags: [desk]
