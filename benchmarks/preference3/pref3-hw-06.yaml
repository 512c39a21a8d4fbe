id: pref3-hw-06
scene: scenes/hw_now_2.yaml
instruction: where does the pen go? put it there
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - ['on', pen, pencil_case]
why: pens were never seen; pencils live in the pencil case
category: unseen_category
