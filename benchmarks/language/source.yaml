# The language benchmark's instructions, written before the reader was tuned.
# Each intent: a scene, the SPEC task-file `expect` (one entry per step), and several
# phrasings. `make_tasks.py` writes one task file per phrasing, split by intent into
# dev/ and test/ (a whole intent goes to one part), so that no test phrasing shares an
# intent with a dev one. Refusals: sentences whose correct result is a refusal.
intents:
  # ---------------------------------------------------------------- desk
  - id: desk-pen-tray
    scene: desk
    expect: [{all: [["on", pen, tray]]}]
    say:
      - pop the pen onto the tray
      - the pen goes on the tray
      - could you put the biro in the tray please
      - I want the pen on the tray, please
      - would you mind putting the blue pen on the tray
      - the blue one should end up on the tray
      - drop my pen into the tray
  - id: desk-mug-behind-tape
    scene: desk
    expect: [{all: [[behind, mug, tape]]}]
    say:
      - the mug should end up behind the tape
      - put the coffee mug behind the roll of tape
      - slide the mug over to the back of the tape
      - can you set the mug down behind the tape
      - mug behind tape
      - place the white mug at the back of the tape
      - I'd like the mug to be behind the tape
  - id: desk-stapler-left-tape
    scene: desk
    expect: [{all: [[left_of, stapler, tape]]}]
    say:
      - shove the stapler over to the left of the tape
      - the stapler belongs to the left of the tape
      - put the stapler on the left-hand side of the tape
      - please move the stapler so it sits left of the tape
      - get the stapler to the left side of the tape please
      - could the stapler go to the left of the tape
      - stapler left of the tape
  - id: desk-phone-beside-mug
    scene: desk
    expect: [{all: [[beside, phone, mug]]}]
    say:
      - lay the cellphone down by the mug
      - put my phone next to the mug
      - the mobile goes beside the mug
      - can you place the smartphone alongside the mug
      - set the phone right next to the mug, thanks
      - I want my phone beside the coffee mug
      - would you mind putting the black phone next to the mug
  - id: desk-marker-tray-then-front
    scene: desk
    expect: [{all: [["on", marker, tray]]}, {all: [[in_front_of, marker, tray]]}]
    say:
      - put the marker on the tray, then move it in front of the tray
      - first put the red marker onto the tray, then put it in front of the tray
      - place the marker on the tray and after that move it in front of the tray
      - put the marker in the tray; once that's done, move it in front of it
      - the marker goes on the tray and then in front of the tray
      - marker onto the tray, then in front of the tray
      - put the marker on the tray. afterwards, move it to the front of the tray
  - id: desk-eraser-off-tray
    scene: desk
    expect: [{all: [["off", eraser, tray]]}]
    say:
      - take the eraser off the tray
      - remove the rubber from the tray
      - could you lift the eraser off of the tray
      - get the eraser out of the tray please
      - the eraser should come off the tray
      - take the pink eraser off the tray
  - id: desk-pen-near-stapler-marker-behind-tape
    scene: desk
    expect: [{all: [[near, pen, stapler], [behind, marker, tape]]}]
    say:
      - put the pen near the stapler and the marker behind the tape
      - the pen goes near the stapler and the marker behind the tape
      - move the pen close to the stapler, and the marker to the back of the tape
      - I want the blue pen near the stapler and the red marker behind the tape
      - place the pen close to the stapler and the marker behind the tape, please
      - pen near the stapler and marker behind the tape
  - id: desk-pen-marker-each-other
    scene: desk
    expect: [{all: [[beside, pen, marker]]}]
    say:
      - put the pen and the marker next to each other
      - place the marker and the pen side by side
      - the pen and marker should be next to each other
      - could you move the pen and the marker beside each other
      - pen and marker next to one another
      - I'd like the pen and the marker side by side
  - id: desk-phone-far-mug
    scene: desk
    expect: [{all: [[far_from, phone, mug]]}]
    say:
      - move the phone far away from the mug
      - keep my cellphone far from the mug
      - the phone should be away from the mug
      - put the mobile phone a long way from the coffee mug
      - could you move my phone far from the mug
      - the smartphone goes far away from the mug
  - id: desk-tape-right-mug
    scene: desk
    expect: [{all: [[right_of, tape, mug]]}]
    say:
      - put the tape to the right of the mug
      - the roll of tape goes on the right of the mug
      - could you slide the tape over to the right-hand side of the mug
      - the grey tape should end up right of the mug
      - I want the sticky tape on the right side of the mug, please
      - would you mind moving the tape to the right of the coffee mug
      - tape to the right of the mug
  # ---------------------------------------------------------------- workshop
  - id: workshop-pliers-crate
    scene: workshop
    expect: [{all: [["on", pliers, crate]]}]
    say:
      - pop the pliers into the crate
      - put the pair of pliers in the crate
      - the red one goes in the crate
      - would you mind putting the pliers on the crate
      - stick the pliers in the crate please
      - I want the pliers in the crate
      - can you drop the red pliers into the crate
  - id: workshop-small-screwdriver-crate
    scene: workshop
    expect: [{all: [["on", screwdriver_2, crate]]}]
    say:
      - put the little screwdriver in the crate
      - the small screwdriver belongs in the crate
      - place the blue screwdriver into the crate
      - move the shorter screwdriver onto the crate
      - could you drop the smaller screwdriver in the crate
      - I want the small screwdriver inside the crate
  - id: workshop-big-screwdriver-near-hammer
    scene: workshop
    expect: [{all: [[near, screwdriver_1, hammer]]}]
    say:
      - put the big screwdriver near the hammer
      - the large screwdriver should be close to the hammer
      - move the yellow screwdriver close by the hammer
      - bring the longer screwdriver near the hammer
      - can you set the bigger screwdriver down near the hammer
      - the big screwdriver goes close to the hammer
  - id: workshop-screwdrivers-crate
    scene: workshop
    expect: [{all: [["on", screwdriver, crate]]}]
    say:
      - put the screwdrivers in the crate
      - put both screwdrivers into the crate
      - the two screwdrivers go in the crate
      - could you put the screwdrivers on the crate please
      - drop both of the screwdrivers in the crate
      - I want both screwdrivers inside the crate
  - id: workshop-wrench-crate-then-behind-hammer
    scene: workshop
    expect: [{all: [["on", wrench, crate]]}, {all: [[behind, wrench, hammer]]}]
    say:
      - put the wrench in the crate, then move it behind the hammer
      - first the wrench goes into the crate, then behind the hammer
      - place the wrench on the crate and then put it behind the hammer
      - put the wrench into the crate. after that, move it behind the hammer
      - can you put the spanner in the crate and after that place it behind the hammer
      - the wrench goes in the crate; once that is done, put it behind the hammer
  - id: workshop-tape-measure-near-pliers
    scene: workshop
    expect: [{all: [[near, tape_measure, pliers]]}]
    say:
      - pick up the tape measure and set it near the pliers
      - grab the tape measure and put it close to the pliers
      - take the measuring tape and place it near the pliers
      - could you pick the tape measure up and drop it near the pliers
      - lift the tape measure and move it near the pliers
      - the tape measure should be near the pliers
  - id: workshop-tape-measure-between
    scene: workshop
    expect: [{all: [[between, tape_measure, hammer, wrench]]}]
    say:
      - put the tape measure between the hammer and the wrench
      - the tape measure should go in between the hammer and the wrench
      - place the tape measure in between the wrench and the hammer
      - move the yellow tape measure between the hammer and the spanner
      - could you put the tape measure between the hammer and the wrench please
      - tape measure between hammer and wrench
  - id: workshop-hammer-beside-wrench
    scene: workshop
    expect: [{all: [[beside, hammer, wrench]]}]
    say:
      - put the hammer next to the spanner
      - the hammer belongs beside the wrench
      - lay the hammer down alongside the wrench
      - could you set the hammer by the spanner
      - I want the hammer next to the wrench
      - move the hammer so it is beside the wrench
  # ---------------------------------------------------------------- toys
  - id: toys-car-basket
    scene: toys
    expect: [{all: [["on", toy_car, basket]]}]
    say:
      - put the toy car in the basket
      - pop the car into the basket
      - the red car goes in the basket
      - can you put the little car inside the basket
      - toss the toy car into the basket
      - I want the car in the basket please
      - the red one belongs in the basket
  - id: toys-teddy-basket
    scene: toys
    expect: [{all: [["on", teddy, basket]]}]
    say:
      - put the teddy in the basket
      - the teddy bear belongs in the basket
      - could you put the bear into the basket
      - would you mind popping the teddy in the basket
      - the brown teddy should end up in the basket
      - I'd like the teddy bear inside the basket
  - id: toys-little-block-beside-big
    scene: toys
    expect: [{all: [[beside, block_1, block_2]]}]
    say:
      - put the little block next to the big block
      - the small block should be beside the large block
      - move the green block next to the yellow block
      - place the tiny block by the big one
      - the smaller block goes next to the bigger block
      - could you put the small green block beside the big yellow block
  - id: toys-ball-far-basket
    scene: toys
    expect: [{all: [[far_from, ball, basket]]}]
    say:
      - move the ball far away from the basket
      - the ball should be far from the basket
      - keep the ball away from the basket
      - put the blue ball a long way from the basket
      - roll the ball far from the basket
      - could you move the ball far away from the basket
  - id: toys-doll-basket-then-ball-there
    scene: toys
    expect: [{all: [["on", doll, basket]]}, {all: [["on", ball, basket]]}]
    say:
      - put the doll in the basket and after that put the ball in there
      - put the pink doll in the basket, then the blue ball in the basket
  - id: toys-one-block-basket-other-front
    scene: toys
    expect:
      - any: [[["on", block_1, basket], [in_front_of, block_2, basket]],
              [["on", block_2, basket], [in_front_of, block_1, basket]]]
    say:
      - put one block in the basket and the other one in front of the basket
      - put one of the blocks in the basket and the other in front of the basket
      - one block goes in the basket and the other block in front of the basket
  - id: toys-doll-front-teddy
    scene: toys
    expect: [{all: [[in_front_of, doll, teddy]]}]
    say:
      - put the pink one in front of the teddy bear
      - the doll goes in front of the teddy
      - could you move the doll in front of the bear
      - place the doll at the front of the teddy bear
      - the doll should end up in front of the teddy
      - I want the pink doll in front of the teddy, please
  - id: toys-ball-left-doll
    scene: toys
    expect: [{all: [[left_of, ball, doll]]}]
    say:
      - roll the ball to the left of the doll
      - the blue ball should be on the left of the doll
      - put the ball on the left hand side of the doll
      - can you put the ball left of the doll
      - I'd like the ball to the left of the doll, thanks
      - the blue one goes to the left of the doll
  - id: toys-car-behind-ball
    scene: toys
    expect: [{all: [[behind, toy_car, ball]]}]
    say:
      - put the toy car behind the ball
      - the car should end up behind the ball
      - can you push the little red car to the back of the ball
      - the toy car goes behind the blue ball
      - place the car at the back of the ball please
      - I'd like the toy car behind the ball
      - would you mind parking the car behind the ball
  # ---------------------------------------------------------------- breakfast
  - id: breakfast-cutlery-near-plate
    scene: breakfast
    expect: [{all: [[near, fork, plate], [near, knife, plate], [near, spoon, plate]]}]
    say:
      - put the cutlery near the plate
      - the cutlery should be close to the plate
      - move all the cutlery near the plate
      - could you bring the silverware close to the plate
      - I want the utensils near the plate please
      - put the fork, the knife and the spoon near the plate
  - id: breakfast-toast-plate
    scene: breakfast
    expect: [{all: [["on", toast, plate]]}]
    say:
      - put the slice of toast on the plate
      - the toast goes on the plate
      - pop the toast onto the plate
      - would you mind laying the toast on the plate
      - I'd like the toast on top of the plate
      - can you put the piece of toast on the plate
  - id: breakfast-egg-right-toast
    scene: breakfast
    expect: [{all: [[right_of, egg, toast]]}]
    say:
      - put the egg to the right of the toast
      - the egg should end up on the right of the toast
      - roll the egg over to the right side of the toast
      - set the egg down on the right-hand side of the toast
      - could you move the egg right of the toast
      - egg to the right of the toast please
  - id: breakfast-jar-behind-spoon
    scene: breakfast
    expect: [{all: [[behind, jar, spoon]]}]
    say:
      - the jam jar goes behind the spoon
      - put the jam jar behind the spoon
      - the jar should be behind the spoon
      - move the red jar to the back of the spoon
      - can the jam jar go behind the spoon
      - would you mind placing the jar behind the spoon
  - id: breakfast-fork-knife-plate-then-beside
    scene: breakfast
    expect:
      - {all: [["on", fork, plate], ["on", knife, plate]]}
      - {all: [[beside, fork, plate], [beside, knife, plate]]}
    say:
      - put the fork and the knife on the plate, then move them next to the plate
      - first place the knife and fork onto the plate, then put them beside it
      - the fork and the knife go on the plate and after that next to the plate
      - put the fork and knife on the plate; once that's done, put them by the plate
      - could you put the fork and the knife on the plate and then set them down next to it
  - id: breakfast-knife-front-toast
    scene: breakfast
    expect: [{all: [[in_front_of, knife, toast]]}]
    say:
      - grab the knife and lay it in front of the toast
      - pick up the knife and put it in front of the toast
      - take the knife and set it down in front of the toast
      - could you pick the knife up and place it in front of the toast
      - the knife goes in front of the toast
      - I'd like the knife in front of the toast
  - id: breakfast-egg-behind-toast
    scene: breakfast
    expect: [{all: [[behind, egg, toast]]}]
    say:
      - would you mind putting the egg behind the toast
      - the egg should end up behind the toast
      - can you move the egg to the back of the toast
      - I want the egg behind the toast, please
      - egg behind the toast
      - place the egg at the back of the toast
  # ---------------------------------------------------------------- fruit
  - id: fruit-lime-bowl
    scene: fruit
    expect: [{all: [["on", lime, bowl]]}]
    say:
      - pop the lime into the bowl
      - the lime belongs in the bowl
      - could you drop the lime in the fruit bowl
      - I want the lime inside the bowl please
      - put the little green fruit in the bowl
      - can you put the lime in the bowl
      - the lime should end up in the bowl
  - id: fruit-berries-beside-banana
    scene: fruit
    expect: [{all: [[beside, strawberry, banana]]}]
    say:
      - put the berries next to the banana
      - the strawberry should be beside the banana
      - move the strawberry next to the banana please
      - set the berry down by the banana
      - place the strawberry alongside the banana
      - would you mind putting the berries beside the banana
  - id: fruit-all-but-banana-near-bowl
    scene: fruit
    expect: [{all: [[near, apple, bowl], [near, pear, bowl], [near, lime, bowl], [near, strawberry, bowl], [near, plum, bowl]]}]
    say:
      - move all the fruit except the banana close to the bowl
      - put every fruit except the banana near the bowl
      - everything but the banana should be near the bowl
      - bring all of the fruit apart from the banana near the bowl
      - put all fruits other than the banana close to the bowl
      - put everything except the banana near the bowl
  - id: fruit-plum-left-bowl
    scene: fruit
    expect: [{all: [[left_of, plum, bowl]]}]
    say:
      - put the purple one to the left of the bowl
      - the purple fruit goes on the left side of the bowl
      - could you move the plum to the left of the bowl
      - I'd like the plum left of the bowl
      - shift the purple plum over to the left of the bowl
      - the plum should be on the left-hand side of the bowl
  - id: fruit-apple-beside-pear-lime-near-strawberry
    scene: fruit
    expect: [{all: [[beside, apple, pear], [near, lime, strawberry]]}]
    say:
      - put the apple next to the pear and the lime near the strawberry
      - the apple goes beside the pear, and the lime close to the strawberry
      - I want the red apple beside the pear and the lime near the strawberry
      - place the apple by the pear and the lime close to the strawberry, please
      - apple next to the pear and lime near the strawberry
  - id: fruit-strawberry-lime-bowl
    scene: fruit
    expect: [{all: [["on", strawberry, bowl], ["on", lime, bowl]]}]
    say:
      - put the strawberry in the bowl and the lime too
      - the strawberry goes in the bowl, and the lime as well
      - drop the strawberry into the bowl and the lime also
      - could you put the strawberry and the lime in the bowl
      - I want the strawberry and the lime inside the bowl
      - the strawberry and the lime belong in the bowl
  - id: fruit-apple-pear-bowl-then-left
    scene: fruit
    expect:
      - {all: [["on", apple, bowl], ["on", pear, bowl]]}
      - {all: [[left_of, apple, bowl], [left_of, pear, bowl]]}
    say:
      - put the apple and the pear in the bowl, then move them to the left of it
      - first put the pear and the apple into the bowl, then put them on the left side of the bowl
      - the apple and pear go in the bowl; after that, move them left of the bowl
      - put both the apple and the pear inside the bowl and then shift them to the left of it
      - place the apple and the pear in the bowl. once that's done, move them to the left of the bowl
  - id: fruit-apple-front-pear
    scene: fruit
    expect: [{all: [[in_front_of, apple, pear]]}]
    say:
      - put the apple in front of the pear
      - the apple should sit in front of the pear
      - move the apple to the front of the pear
      - place the apple just in front of the pear
      - could you put the red apple in front of the pear
      - the apple goes in front of the pear please
  # ---------------------------------------------------------------- garden
  - id: garden-zucchini-board
    scene: garden
    expect: [{all: [["on", zucchini, board]]}]
    say:
      - put the courgette on the cutting board
      - the zucchini goes on the board
      - lay the courgette onto the chopping board
      - would you mind putting the zucchini on the cutting board
      - I want the green courgette on the board please
      - place the zucchini on top of the cutting board
  - id: garden-left-tomato-board
    scene: garden
    expect: [{all: [["on", tomato_1, board]]}]
    say:
      - put the left tomato on the cutting board
      - the tomato on the left goes on the board
      - move the leftmost tomato onto the board
      - can you put the left-hand tomato on the board
      - the left tomato belongs on the chopping board
      - place the left tomato on top of the board
  - id: garden-right-tomato-near-pepper
    scene: garden
    expect: [{all: [[near, tomato_2, pepper]]}]
    say:
      - put the right tomato near the pepper
      - the rightmost tomato should be close to the pepper
      - move the tomato on the right close to the pepper
      - bring the right-hand tomato near the orange pepper
      - could you put the right tomato close to the pepper
      - the right tomato goes near the pepper
  - id: garden-onion-garlic-together
    scene: garden
    expect: [{all: [[together, onion, garlic]]}]
    say:
      - put the onion and the garlic together
      - group the onion and the garlic together
      - could you put the garlic together with the onion
      - I want the onion and garlic together
      - bring the onion and the garlic close together
      - the onion and the garlic should be together
  - id: garden-garlic-between-tomatoes
    scene: garden
    expect: [{all: [[between, garlic, tomato_1, tomato_2]]}]
    say:
      - put the garlic between the tomatoes
      - the garlic goes in between the two tomatoes
      - place the garlic between the left tomato and the right tomato
      - move the white garlic between both tomatoes
      - could you put the garlic in between the tomatoes
      - garlic between the tomatoes please
  - id: garden-left-tomato-board-then-other-beside
    scene: garden
    expect: [{all: [["on", tomato_1, board]]}, {all: [[beside, tomato_2, tomato_1]]}]
    say:
      - put the left tomato on the board, then put the other one next to it
      - first the left tomato goes onto the cutting board, then the other tomato goes beside it
      - place the leftmost tomato on the board and after that put the other tomato next to it
      - put the left tomato on the cutting board. once that's done, set the other one by it
      - put the left tomato on the board and then the other one beside it
  - id: garden-onion-far-board
    scene: garden
    expect: [{all: [[far_from, onion, board]]}]
    say:
      - move the onion far away from the cutting board
      - the onion should be far from the board
      - keep the onion well away from the chopping board
      - put the onion a long way from the board
      - could you move the onion far from the cutting board
      - the onion goes far away from the board
  - id: garden-vegetables-except-board
    scene: garden
    expect: [{all: [[near, zucchini, onion], [near, tomato_1, onion], [near, tomato_2, onion], [near, pepper, onion], [near, garlic, onion]]}]
    say:
      - put all the vegetables near the onion
      - move the vegetables close to the onion
      - every vegetable should be near the onion
      - could you bring all the veg close to the onion
      - put everything except the cutting board near the onion
  # Added while tuning on dev: "too" keeps the earlier placement (the doll stays in).
  - id: toys-doll-basket-then-ball-too
    scene: toys
    part: dev
    expect: [{all: [["on", doll, basket]]}, {all: [["on", ball, basket], ["on", doll, basket]]}]
    say:
      - put the doll in the basket, then put the ball there too
      - first the doll goes in the basket, then the ball as well
      - pop the doll in the basket, and then the ball too
      - the doll goes into the basket. then put the ball there as well
refusals:
  - {scene: desk, say: put the black one on the tray, why: phone and stapler are both black}
  - {scene: desk, say: put the pen in the middle of the table, why: no SPEC relation}
  - {scene: desk, say: move the stapler 10 cm to the right, why: distances are not SPEC relations}
  - {scene: desk, say: swap the pen and the marker, why: no swap relation}
  - {scene: desk, say: put the mug under the tray, why: no under relation}
  - {scene: desk, say: put the pen in the mug, why: the mug is not a support}
  - {scene: desk, say: put the laptop on the tray, why: no laptop}
  - {scene: desk, say: do not put the pen on the tray, why: negation}
  - {scene: desk, say: rotate the phone by 90 degrees, why: no rotation relation}
  - {scene: desk, say: move the tape to the left, why: no reference object}
  - {scene: workshop, say: put the screwdriver in the crate, why: two screwdrivers}
  - {scene: workshop, say: put the yellow one next to the hammer, why: screwdriver_1 and tape_measure are yellow}
  - {scene: workshop, say: hang the hammer above the crate, why: no above relation}
  - {scene: workshop, say: put the wrench in the corner of the table, why: no corner relation}
  - {scene: workshop, say: line up the tools in a row, why: no row relation}
  - {scene: workshop, say: put the pliers at the edge of the table, why: no edge relation}
  - {scene: toys, say: put the block in the basket, why: two blocks}
  - {scene: toys, say: put the toy car on the teddy bear, why: the teddy is not a support}
  - {scene: toys, say: put the teddy upside down in the basket, why: orientation is not a SPEC relation}
  - {scene: toys, say: put the ball 5 centimetres behind the doll, why: distances are not SPEC relations}
  - {scene: toys, say: throw the ball across the room, why: not a placement}
  - {scene: toys, say: put it in the basket, why: the pronoun refers to nothing}
  - {scene: breakfast, say: put the fork inside the egg, why: the egg is not a support (an ellipsoid is not stackable either)}
  - {scene: breakfast, say: put the knife in the middle of the plate, why: no middle relation}
  - {scene: breakfast, say: put the cup on the plate, why: no cup}
  - {scene: breakfast, say: switch the fork and the knife, why: no swap relation}
  - {scene: breakfast, say: arrange the cutlery in a circle around the plate, why: no circle relation}
  - {scene: breakfast, say: put the toast underneath the plate, why: no under relation}
  - {scene: fruit, say: put the red one in the bowl, why: apple and strawberry are red}
  - {scene: fruit, say: put the green fruit next to the banana, why: pear and lime are green}
  - {scene: fruit, say: put the orange in the bowl, why: no orange}
  - {scene: fruit, say: peel the banana, why: not a placement}
  - {scene: fruit, say: put the apple at the centre of the table, why: no centre relation}
  - {scene: fruit, say: stack the fruit in a pyramid, why: no pyramid relation}
  - {scene: garden, say: put the tomato on the board, why: two tomatoes}
  - {scene: garden, say: put the onion 3 inches in front of the pepper, why: distances are not SPEC relations}
  - {scene: garden, say: cut the zucchini on the board, why: cutting is not a placement}
  - {scene: garden, say: put the pepper opposite the garlic, why: no opposite relation}
  - {scene: garden, say: put the courgette below the board, why: no below relation}
  - {scene: garden, say: never move the garlic near the onion, why: negation}
# A fresh part, written after the test part had been read once (and the reader changed
# once after that): a new scene and new sentences, read once, to check the change.
fresh_intents:
  - id: bathroom-soap-tray
    scene: bathroom
    expect: [{all: [["on", soap, tray]]}]
    say:
      - pop the soap onto the tray
      - the bar of soap belongs on the tray
      - would you mind moving the green soap onto the tray
      - I want the soap on the tray
      - soap on the tray please
  - id: bathroom-toothbrush-beside-bottle
    scene: bathroom
    expect: [{all: [[beside, toothbrush, bottle]]}]
    say:
      - lay the toothbrush down next to the bottle
      - the toothbrush should sit beside the bottle
      - can you put the blue toothbrush by the bottle
      - place the toothbrush alongside the red bottle
      - put my toothbrush right next to the bottle
  - id: bathroom-small-cup-tray
    scene: bathroom
    expect: [{all: [["on", cup_1, tray]]}]
    say:
      - put the small cup on the tray
      - the little cup goes onto the tray
      - could you set the white cup on the tray
      - move the smaller cup to the tray
      - place the tiny cup on top of the tray
  - id: bathroom-sponge-left-then-front
    scene: bathroom
    expect: [{all: [[left_of, sponge, bottle]]}, {all: [[in_front_of, sponge, bottle]]}]
    say:
      - put the sponge to the left of the bottle, then move it in front of the bottle
      - first the sponge goes left of the bottle, and after that in front of it
      - place the yellow sponge on the left side of the bottle; once that's done, put it in front of the bottle
      - put the sponge left of the bottle and then in front of the bottle
  - id: bathroom-comb-near-cup-soap-behind-sponge
    scene: bathroom
    expect: [{all: [[near, comb, cup_2], [behind, soap, sponge]]}]
    say:
      - put the comb near the pink cup and the soap behind the sponge
      - the comb goes close to the big cup, and the soap to the back of the sponge
      - move the black comb near the larger cup and the soap behind the sponge
      - comb near the big cup and soap behind the sponge
      - I'd like the comb close to the pink cup and the soap behind the sponge
  - id: bathroom-bottle-tray
    scene: bathroom
    expect: [{all: [["on", bottle, tray]]}]
    say:
      - grab the bottle and drop it onto the tray
      - take the shampoo bottle and set it down on the tray
      - could you pick the bottle up and place it on the tray
      - lift the red bottle and put it on the tray
      - the bottle should end up on the tray
  - id: bathroom-one-cup-tray-other-front
    scene: bathroom
    expect:
      - any: [[["on", cup_1, tray], [in_front_of, cup_2, tray]],
              [["on", cup_2, tray], [in_front_of, cup_1, tray]]]
    say:
      - put one cup on the tray and the other one in front of the tray
      - one of the cups goes on the tray and the other cup in front of the tray
      - put one of the cups on the tray and the other in front of the tray
  - id: bathroom-soap-sponge-each-other
    scene: bathroom
    expect: [{all: [[beside, soap, sponge]]}]
    say:
      - put the soap and the sponge next to each other
      - place the sponge and soap side by side
      - the soap and the sponge should be beside one another
      - could you put the soap and sponge next to one another
  - id: bathroom-toothbrush-far-tray
    scene: bathroom
    expect: [{all: [[far_from, toothbrush, tray]]}]
    say:
      - keep the toothbrush far away from the tray
      - move the toothbrush well away from the tray
      - the toothbrush should be far from the tray
      - put the blue toothbrush a long way from the tray
  - id: bathroom-comb-between-cups
    scene: bathroom
    expect: [{all: [[between, comb, cup_1, cup_2]]}]
    say:
      - put the comb between the cups
      - the comb goes in between the two cups
      - place the comb between the small cup and the big cup
      - move the black comb between both cups
fresh_refusals:
  - {scene: bathroom, say: put the cup on the tray, why: two cups}
  - {scene: bathroom, say: put the soap under the tray, why: no under relation}
  - {scene: bathroom, say: put the toothbrush 5 cm left of the bottle, why: distances are not SPEC relations}
  - {scene: bathroom, say: swap the soap and the sponge, why: no swap relation}
  - {scene: bathroom, say: put the towel on the tray, why: no towel}
  - {scene: bathroom, say: put the sponge in the bottle, why: the bottle is not a support}
  - {scene: bathroom, say: do not move the comb, why: negation}
  - {scene: bathroom, say: put the bottle in the corner, why: no corner relation}
  - {scene: bathroom, say: rotate the comb, why: no rotation relation}
  - {scene: bathroom, say: put the soap next to it, why: the pronoun refers to nothing}
