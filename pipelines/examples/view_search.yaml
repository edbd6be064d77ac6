# The method's search loop as pipeline text, with seeded coins (std.chance)
# standing in for the real stages: search until the target is found, no
# feasible view remains or the view budget is spent; then, if the target's
# geometry is incomplete, one refinement view from the same budget. Views are
# counted after the initial observation, refinement included, by the one
# sub-program that takes a view.
bcse: 1
name: view_search
description: Search until found, no feasible view or budget spent; one refinement view from the same budget (std stages only).
stages:
  sensor:   {plugin: std.chance, params: {p: 0.3}}   # Point finds the target in a new view
  planner:  {plugin: std.chance, params: {p: 0.85}}  # a feasible view with a motion plan remains
  geometry: {plugin: std.chance, params: {p: 0.5}}   # the target's geometry is complete enough to grasp
subprograms:
  take_view:                       # execute a view, integrate, Point: one view of the budget
    in: {views: int}
    out: {views: int, found: bool}
    do:
      - set: {views: views + 1}
      - call: sensor.draw
        out: {hit: found}
program:
  - set: {views: 0, view_budget: 4, feasible: true, complete: false, refined: false}
  - call: sensor.draw              # the initial observation, not counted
    out: {hit: found}
  - if: not found
    then:
      - loop: search
        budget: 16                 # a hard bound; the view budget is what stops the search
        until: found or not feasible or views >= view_budget
        do:
          - call: planner.draw
            out: {hit: feasible}
          - if: feasible
            then:
              - run: take_view
  - if: found
    then:
      - call: geometry.draw
        out: {hit: complete}
      - if: not complete and views < view_budget
        then:
          - run: take_view         # the refinement view
            out: {found: complete}
          - set: {refined: true}
result:
  success: found and complete
  record: [found, complete, views, refined, feasible]
