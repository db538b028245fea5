# approach_far.yaml with the front camera blind for the whole flight: the area search flies its
# spiral over the whole area (mission: area_search_radius_m), comes home and ends the mission
# aborted (search_area_exhausted), hovering where it began (test/closed_loop/search_area_exhausted.test).
include: approach_far.yaml
faults:
  occlusions:
    - {camera: front, start_s: 0.0, duration_s: 100000.0}
