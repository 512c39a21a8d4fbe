id: kids-08
scene: scenes/kids_play_table.yaml
category: pronoun
instruction: "put one play-doh in front of the plate and the other one behind it"
expect:
  - any:
      - [[in_front_of, playdoh_1, plate], [behind, playdoh_2, plate]]
      - [[in_front_of, playdoh_2, plate], [behind, playdoh_1, plate]]
why: "\"it\" = the plate; either tub may go in front"
