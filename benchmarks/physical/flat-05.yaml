id: phys-flat-05
category: flat
tags: [flat, phone, tight]
scene: scenes/desk_pens.yaml
instruction: put the phone back on the notebook
why: "the phone is 8 mm thick and 7.1 cm wide; the RG2's fingertips reach down to 3 mm above the table and hold the phone's side (the author's brief wrongly said ~1.5 cm is needed, so the author wrote a refusal; corrected in benchmarks/physical/README.md); the 2 cm gap to the notebook takes one finger"
expect:
  - all: [["on", phone, notebook]]
