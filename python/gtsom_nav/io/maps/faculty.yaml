image: faculty.png
mode: trinary
resolution: 0.10000000149011612
origin: [-53.0, -52.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
unknown_is_wall: true
starts: [[-22.0, -10.0, 0.0]]
goal: [8.0, -14.0, 1.0]
