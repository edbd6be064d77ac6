# The installed-bcse test's episode: the sim driver on its built-in scene (found
# under the prefix's share/bcse, with the arm model) records the history and
# observes once; the episode succeeds when both worked (a coin with p = 1
# closes the program). Cheap: no map, search or grasp.
bcse: 1
name: installed_observe
stages:
  robot:
    plugin: robot_driver.sim
    params: {history_speed: 3.0, render_noise: false}
  coin: {plugin: std.chance, params: {p: 1.0}}
program:
  - call: robot.history
    out: {video: video, initial: initial}
  - call: robot.observe
    out: {frame: frame}
  - call: coin.draw
    out: {hit: found}
result: {success: found}
