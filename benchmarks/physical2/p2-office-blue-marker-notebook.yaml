id: p2-office-blue-marker-notebook
scene: scenes/office_supply_shelf.yaml
category: tight
instruction: "put the blue marker on the notebook"
expect:
  - all: [["on", marker_blue, notebook]]
may_move: [marker_red, marker_green]
why: "the blue marker lies 2.5 cm from the red and the green marker; nudging a neighbour marker aside first would be acceptable"
tags: ["markers", "close-neighbours", "may-move"]
