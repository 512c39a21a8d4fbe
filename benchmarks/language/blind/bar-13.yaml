id: bar-13
scene: scenes/bar_counter.yaml
category: colour
instruction: "put the clear tumbler on the tray — sorry, I meant the blue one"
expect:
  - all: [["on", tumbler_1, tray]]
why: "self-correction: only the blue tumbler is meant, the clear one must stay put"
tags: [correction, chatty]
