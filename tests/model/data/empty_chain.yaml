name: bad
links: []
