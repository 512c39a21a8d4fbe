id: lang4-bathroom-13
scene: scenes/bathroom_counter.yaml
instruction: "put both nail polishes together beside the basket"
expect:
  - all: [["together", "nail_polish_1", "nail_polish_2"], ["beside", "nail_polish_1", "basket"], ["beside", "nail_polish_2", "basket"]]
category: gather
tags: [gather, plural, count]
