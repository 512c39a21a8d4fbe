id: phys3-hotel-7
scene: scenes/hotel_desk.yaml
instruction: put the phone on the book
expect:
- all:
  - ['on', phone, book]
category: flat
tags: [flat-to-flat]
