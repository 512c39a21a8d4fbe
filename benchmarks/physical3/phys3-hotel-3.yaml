id: phys3-hotel-3
scene: scenes/hotel_desk.yaml
instruction: put the card box on the book
expect:
- all:
  - ['on', card_box, book]
category: flat
tags: [onto-flat]
