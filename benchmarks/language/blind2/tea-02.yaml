id: lang2-tea-02
scene: scenes/tea_for_guests.yaml
instruction: "the cup that's on the saucer... put it on the tray. please. I'm so tired."
expect:
  - all: [["on", cup_1, tray]]
category: relation-ref
why: "only cup_1 stands on a saucer"
tags: [tired-parent, tea_for_guests]
