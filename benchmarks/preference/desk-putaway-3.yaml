id: desk-putaway-3
category: put-away
scene: scenes/desk_messy_4.yaml
memory:
  - scenes/desk_mem_1.yaml
  - scenes/desk_mem_2.yaml
  - scenes/desk_mem_3.yaml
  - scenes/desk_mem_4.yaml
today: 2026-12-21
instruction: could you put my notebook back where it goes?
expect:
  - all:
      - [right_of, notebook, laptop]
why: the notebook lies on the laptop; in the most recent memory it sits right of the laptop (on it only in the older weekend memory)
tags: [desk, single-object, anchor-moved]
