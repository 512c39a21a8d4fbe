id: pref4-vanity-04
scene: scenes/vanity_c1.yaml
memory:
  - scenes/vanity_everyday.yaml
  - scenes/vanity_nightout.yaml
  - scenes/vanity_0409.yaml
today: 2025-04-10
instruction: "put my ring back"
expect:
  - all: [["on", ring, ring_dish], ["off", ring, palette]]
category: preference
tags: [where-it-belongs, single, on-top-of-other]
