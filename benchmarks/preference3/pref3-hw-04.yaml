id: pref3-hw-04
scene: scenes/hw_now_1.yaml
instruction: Could you put the eraser back where it was on the 18th?
memory: [scenes/hw_mem_friday.yaml, scenes/hw_mem_sunday.yaml]
today: 2026-12-21
expect:
- all:
  - [right_of, eraser, pencil_case]
category: like_day
tags: [restore_some, date]
