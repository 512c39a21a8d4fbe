id: craft-12
scene: scenes/craft_table.yaml
category: verb
instruction: "clear everything off the cutting mat"
expect:
  - all: [["off", scissors, cutting_mat], ["off", craft_knife, cutting_mat]]
