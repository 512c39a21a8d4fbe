name: hotel_desk
workspace: {size: [0.70, 0.50]}
objects:
  - {id: room_service_tray, label: tray, shape: box, size: [0.32, 0.22, 0.02], pose: [-0.18, 0.13, 0], support: true, container: true, wall: 0.005, color: [0.35, 0.2, 0.1], mass: 0.7}
  - {id: knife, label: knife, shape: box, size: [0.21, 0.02, 0.012], pose: [-0.225, 0.21, 0], z: 0.005, "on": room_service_tray, color: [0.8, 0.8, 0.82], mass: 0.06}
  - {id: fork, label: fork, shape: box, size: [0.19, 0.025, 0.015], pose: [-0.225, 0.16, 0], z: 0.005, "on": room_service_tray, color: [0.8, 0.8, 0.82], mass: 0.05}
  - {id: spoon, label: spoon, shape: box, size: [0.18, 0.04, 0.015], pose: [-0.225, 0.10, 0], z: 0.005, "on": room_service_tray, color: [0.8, 0.8, 0.82], mass: 0.05}
  - {id: sugar_bowl, label: sugar bowl, shape: cylinder, size: [0.07, 0.07, 0.05], pose: [-0.065, 0.17, 0], z: 0.005, "on": room_service_tray, support: true, container: true, wall: 0.003, color: [1.0, 1.0, 1.0], mass: 0.12}
  - {id: notepad, label: notepad, shape: box, size: [0.15, 0.21, 0.008], pose: [0.10, 0.13, 0], support: true, color: [1.0, 1.0, 0.97], mass: 0.12}
  - {id: phone, label: phone, shape: box, size: [0.147, 0.071, 0.008], pose: [0.10, 0.13, 90], z: 0.008, "on": notepad, color: [0.1, 0.1, 0.1], mass: 0.17}
  - {id: book, label: book, shape: box, size: [0.15, 0.23, 0.03], pose: [0.27, 0.10, 0], support: true, color: [0.7, 0.1, 0.1], mass: 0.45}
  - {id: coaster_1, label: coaster, shape: cylinder, size: [0.10, 0.10, 0.006], pose: [-0.22, -0.10, 0], support: true, color: [0.75, 0.6, 0.4], mass: 0.02}
  - {id: glass, label: glass, shape: cylinder, size: [0.07, 0.07, 0.12], pose: [-0.22, -0.10, 0], z: 0.006, "on": coaster_1, support: true, container: true, wall: 0.003, mass: 0.2}
  - {id: coaster_2, label: coaster, shape: cylinder, size: [0.10, 0.10, 0.006], pose: [-0.05, -0.10, 0], support: true, color: [0.75, 0.6, 0.4], mass: 0.02}
  - {id: mug, label: mug, shape: cylinder, size: [0.085, 0.085, 0.095], pose: [0.12, -0.10, 0], support: true, container: true, wall: 0.004, color: [1.0, 1.0, 1.0], mass: 0.3}
  - {id: card_box, label: card box, shape: box, size: [0.09, 0.065, 0.02], pose: [0.10, -0.21, 0], color: [0.1, 0.3, 0.8], mass: 0.1}
  - {id: key_card, label: key card, shape: box, size: [0.086, 0.054, 0.0008], pose: [0.27, -0.12, 0], color: [0.9, 0.8, 0.3], mass: 0.005}
  - {id: remote, label: remote, shape: box, size: [0.17, 0.045, 0.02], pose: [-0.15, -0.215, 0], color: [0.1, 0.1, 0.1], mass: 0.12}
