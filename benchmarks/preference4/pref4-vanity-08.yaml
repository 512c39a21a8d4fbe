# "the nail polish" = both bottles (a kind, not one object); last time = 9 April, front right.
id: pref4-vanity-08
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "only the nail polish, like last time"
expect:
  - all: [[in_front_of, nail_polish_1, compact], [right_of, nail_polish_1, palette], [together, nail_polish_1, nail_polish_2]]
category: preference
tags: [partial, like-last-time, newest-memory, terse]
