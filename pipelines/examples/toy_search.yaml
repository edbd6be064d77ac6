# A bounded search loop over a
# seeded coin, exercising calls, a loop with a budget and a branch.
bcse: 1
name: toy_search
description: Toy bounded search over a seeded coin (std stages only).
stages:
  sensor:
    plugin: std.chance
    params: {p: 0.35}
  views:
    plugin: std.counter
    params: {limit: 6}
program:
  - loop: search
    budget: 6
    until: found
    do:
      - call: views.next
        out: {count: views_used, done: budget_spent}
      - call: sensor.draw
        out: {hit: found}
  - if: found
    then:
      - call: views.next
        out: {count: views_total, done: over}
    else:
      - call: views.next
        out: {count: views_total, done: over}
result:
  success: found
  record: [found, views_used]
