# Queries only: the fixture driver fixture.query_list reads nothing else.
name: table_b
queries:
  - {id: q3, instruction: "pick up the ball that was moved last", target: ball, expect: visible}
  - {id: q4, instruction: "pick up the box that went behind the wall", target: box, expect: hidden}
