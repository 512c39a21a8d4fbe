id: lang4-bathroom-10
scene: scenes/bathroom_counter.yaml
instruction: "clear the tray"
expect:
  - all: [["off", "bottle_1", "tray"], ["off", "nail_polish_1", "tray"]]
category: clear
tags: [clear, terse]
