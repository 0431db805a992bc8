image: faculty.png
mode: trinary
resolution: 0.10000000149011612
origin: [-49.09999994188547, -48.69999995082617, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
starts: [[-20.0, -5.0, 0.0], [0.0, 8.0, -1.5707963267948966]]
goal: [7.0, -36.0]
unknown_is_wall: true
free_opening: 0.15
reachable_only: true
