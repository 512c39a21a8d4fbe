id: lang4-craft-02
scene: scenes/craft_table.yaml
instruction: "Put the small pom pom in the bowl. If the big one's in the way just take it out."
expect:
  - all: [["on", "pompom_1", "bowl"]]
may_move: [pompom_2]
why: "the big pom pom sits in the middle of the 10 cm bowl and leaves no room for the small one: it has to come out (the sentence allows it)"
category: making-room
tags: [comparison, may-move, container-full, polite]
