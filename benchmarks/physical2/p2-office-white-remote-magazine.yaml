id: p2-office-white-remote-magazine
scene: scenes/office_supply_shelf.yaml
category: tight
instruction: "put the white remote on the magazine"
expect:
  - all: [["on", remote_white, magazine]]
why: "the white remote lies 2 cm from the black one; the magazine already carries the wallet"
tags: ["remotes", "close-neighbours", "crowded-support"]
