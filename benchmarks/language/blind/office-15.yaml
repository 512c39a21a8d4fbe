id: office-15
scene: scenes/home_office.yaml
category: category
instruction: "gather all the stationery together"
expect:
  - all: [[together, pen, highlighter, stapler, sticky_notes, tape_dispenser]]
may_move: [pen_tray]
why: "stationery = pens, highlighter, stapler, sticky notes, tape dispenser; the pen tray is a holder (allowed to move since the highlighter sits in it); mugs, bottle, mouse, laptop are not stationery"
tags: [verb]
