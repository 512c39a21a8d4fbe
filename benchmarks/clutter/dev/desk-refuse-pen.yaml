id: clutter-desk-refuse-pen
category: already
tags: [no_room, boxed_in, already_holds]
scene: ../scenes/desk.yaml
instruction: put the pen next to the mug
# Written as a refusal (the pen is boxed in by the book, too wide for the RG2), but the pen
# already lies 9.6 cm from the mug, within beside's 10 cm: the instruction holds as the table
# stands, and the correct plan moves nothing (a relation that already holds costs no move).
why: already beside the mug (gap 9.6 cm); the boxed-in pen must not be touched
expect:
  - all: [[beside, pen, mug]]
may_move: []
