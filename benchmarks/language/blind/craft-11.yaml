id: craft-11
scene: scenes/craft_table.yaml
category: category
instruction: "put all the painting stuff in the basket"
expect:
  - all: [["on", "paint pot", basket], ["on", paintbrush, basket]]
why: "painting stuff = three paint pots + paintbrush"
