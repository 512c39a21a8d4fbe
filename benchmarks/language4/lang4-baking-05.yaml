id: lang4-baking-05
scene: scenes/baker_counter.yaml
instruction: "put the white egg in the small bowl, take the brown one out if it's in the way"
expect:
  - all: [["on", "egg_3", "bowl_2"]]
may_move: [egg_1]
why: "the brown egg lies in the middle of the 13 cm bowl; a second egg fits only once it is moved"
category: making-room
tags: [may-move, container-full, colour, comparison]
