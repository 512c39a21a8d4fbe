id: lang2-tea-10
scene: scenes/tea_for_guests.yaml
instruction: "Take the milk jug off the tray and put it next to the cake plate."
expect:
  - all: [["off", milk_jug, tray], [beside, milk_jug, cake_plate]]
category: pronoun
tags: [neutral, tea_for_guests]
