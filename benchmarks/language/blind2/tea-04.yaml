id: lang2-tea-04
scene: scenes/tea_for_guests.yaml
instruction: "Cup most right, put beside sugar bowl."
expect:
  - all: [[beside, cup_3, sugar_bowl]]
category: position-ref
why: "rightmost cup is the blue cup_3; the sugar bowl stands on the tray, so the cup goes on the tray"
tags: [non-native, tea_for_guests]
