# The Apartment. Metres, REP-103: x right, y up, yaw counter-clockwise,
# origin at the outer lower-left corner. Walls are 0.10 m thick and centred on their segment;
# a wall's solid is NOT extended past its end points, so a doorway is exactly the gap between
# two wall pieces. The outer horizontals run from -0.05 to 12.05 so the corners are solid.
#
#   y=9  +-----------+-----------+-----------+
#        |  room A   |  room B   |  room C   |     A and C: mirror images about x = 6,
#   y=5.5+--  --------------  ---------  ----+     translates of each other but for the
#        |            corridor               |     doorway (A 1.5-2.4, C 9.6-10.5: 10 cm).
#   y=4  +-------  ------------------------- +
#        |  living room        |  kitchen    |     partial wall x = 7.5, y 0-2.6
#   y=0  +---------------------+-------------+
name: apartment
wall_thickness: 0.10
default_friction: 0.8
walls:
  # Outer rectangle (0,0)-(12,9).
  - {id: outer_south, from: [-0.05, 0.0], to: [12.05, 0.0]}
  - {id: outer_north, from: [-0.05, 9.0], to: [12.05, 9.0]}
  - {id: outer_west, from: [0.0, 0.0], to: [0.0, 9.0]}
  - {id: outer_east, from: [12.0, 0.0], to: [12.0, 9.0]}
  # y = 5.5, doorways A (1.5, 2.4), B (5.55, 6.45), C (9.6, 10.5).
  - {id: bedrooms_south_1, from: [0.0, 5.5], to: [1.5, 5.5]}
  - {id: bedrooms_south_2, from: [2.4, 5.5], to: [5.55, 5.5]}
  - {id: bedrooms_south_3, from: [6.45, 5.5], to: [9.6, 5.5]}
  - {id: bedrooms_south_4, from: [10.5, 5.5], to: [12.0, 5.5]}
  # A | B | C.
  - {id: wall_ab, from: [4.0, 5.5], to: [4.0, 9.0]}
  - {id: wall_bc, from: [8.0, 5.5], to: [8.0, 9.0]}
  # y = 4, opening (3.0, 4.5): the corridor junction into the living room.
  - {id: corridor_south_1, from: [0.0, 4.0], to: [3.0, 4.0]}
  - {id: corridor_south_2, from: [4.5, 4.0], to: [12.0, 4.0]}
  # Partial wall between the living room (left) and the kitchen (right).
  - {id: kitchen_partial, from: [7.5, 0.0], to: [7.5, 2.6]}
boxes:
  # Room A.
  - {id: bed_a, box: [1.2, 7.0, 2.8, 8.95]}
  - {id: desk_a_west, box: [0.05, 7.6, 0.75, 8.4]}
  - {id: desk_a_east, box: [3.25, 7.6, 3.95, 8.4]}
  # Room C.
  - {id: bed_c, box: [9.2, 7.0, 10.8, 8.95]}
  - {id: desk_c_west, box: [8.05, 7.6, 8.75, 8.4]}
  - {id: desk_c_east, box: [11.25, 7.6, 11.95, 8.4]}
  # Room B.
  - {id: desk_b, box: [4.05, 8.2, 5.2, 8.95]}
  - {id: shelf_b, box: [7.6, 6.0, 7.95, 8.0]}
  # Living room.
  - {id: sofa, box: [0.6, 0.3, 2.6, 1.1]}
  - {id: coffee_table, box: [1.1, 1.8, 2.1, 2.4]}
  - {id: dining_table, box: [5.0, 1.4, 6.4, 2.4]}
  - {id: tv_stand, box: [0.05, 2.5, 0.45, 3.6]}
  # Kitchen.
  - {id: counter, box: [7.55, 0.05, 11.95, 0.7]}
  - {id: island, box: [9.4, 1.8, 10.6, 2.5]}
  - {id: fridge, box: [11.3, 3.0, 11.95, 3.95]}
doors:
  # Room B's door fills its doorway when closed.
  - {id: room_b, box: [5.55, 5.45, 6.45, 5.55], open: true}
friction_zones:
  - {id: wet_kitchen, box: [8.0, 1.0, 11.0, 1.7], friction: 0.2}
rooms:
  # Floor regions between wall faces.
  - {id: room_a, box: [0.05, 5.55, 3.95, 8.95]}
  - {id: room_b, box: [4.05, 5.55, 7.95, 8.95]}
  - {id: room_c, box: [8.05, 5.55, 11.95, 8.95]}
  - {id: corridor, box: [0.05, 4.05, 11.95, 5.45]}
  - {id: living_room, box: [0.05, 0.05, 7.45, 3.95]}
  - {id: kitchen, box: [7.55, 0.05, 11.95, 3.95]}
