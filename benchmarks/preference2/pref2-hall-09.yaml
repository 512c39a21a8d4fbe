id: pref2-hall-09
category: like-named
scene: scenes/hallway_now_1.yaml
memory: [scenes/hallway_2026-12-14.yaml, scenes/hallway_guests.yaml, scenes/hallway_2026-12-20.yaml]
today: 2026-12-21
instruction: put the sunglasses case where it was for the guests
expect:
  - all:
      - [in_front_of, sunglasses_case, lamp]
may_move: []
why: "one object from the named memory; everything else stays"
tags: [named, single-object]
