id: lang4-sewing-02
scene: scenes/sewing_table.yaml
instruction: "tidy the spools into the sewing box"
expect:
  - all: [["on", "spool", "sewing_box"]]
category: tidy
tags: [tidy, plural, container]
