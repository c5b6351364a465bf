# expect: :4:3: robots.hunter: duplicate robot; each robot may appear once
robots:
  hunter: {}
  hunter: {host: h2}
