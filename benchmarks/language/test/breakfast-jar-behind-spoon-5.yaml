id: breakfast-jar-behind-spoon-5
category: single
tags: [breakfast-jar-behind-spoon]
scene: ../scenes/breakfast.yaml
instruction: can the jam jar go behind the spoon
expect:
- all:
  - [behind, jar, spoon]
