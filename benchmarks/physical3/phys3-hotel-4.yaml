id: phys3-hotel-4
scene: scenes/hotel_desk.yaml
instruction: put the remote and the card box on the book
expect:
- all:
  - ['on', remote, book]
  - ['on', card_box, book]
why: 17 cm remote must lie along the book's length for both to fit
category: pack
tags: [onto-flat, several]
