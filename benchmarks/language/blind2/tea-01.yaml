id: lang2-tea-01
scene: scenes/tea_for_guests.yaml
instruction: "Would you be so kind as to move the muffin onto the tray, please?"
expect:
  - all: [["on", muffin, tray]]
category: plain
tags: [very-polite, tea_for_guests]
