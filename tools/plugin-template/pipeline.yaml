# Uses the template's stage next to the framework's own std stages: count
# views until the count passes the threshold.
bcse: 1
name: template-demo
stages:
  views: {plugin: std.counter, params: {limit: 10}}
  gate: {plugin: my.threshold, params: {threshold: 3}}
program:
  - loop: count
    budget: 5
    until: above
    do:
      - call: views.next
      - call: gate.check
        in: {x: count}
result:
  success: above
  record: [count]
