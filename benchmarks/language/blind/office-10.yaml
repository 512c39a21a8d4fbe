id: office-10
scene: scenes/home_office.yaml
category: colour
instruction: "group the yellow things together"
expect:
  - all: [[together, highlighter, sticky_notes]]
why: "yellow = highlighter and sticky-note pad"
tags: [verb, category]
