world: {name: gridworld, map: block, size: 9}
reward: {name: pzr}
tracker: {policy: still}
target: {policy: random}
episode: {max_steps: 5}
plugins: []
