id: pref4-vanity-05
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "put the lipsticks away"
expect:
  - all: [["on", lipstick, organizer]]
category: preference
tags: [put-away-category, unseen-same-label, label-argument]
