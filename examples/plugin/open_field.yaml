# The example plugin's world, reward and policies in one scenario. `plugins:` paths are
# relative to this file: the build copies it next to example_plugin.so.
#   advat eval build-example/open_field.yaml --episodes 3 --out /tmp/ex
plugins: [example_plugin.so]
world: {name: open_field, size: 25, view: 5}
reward: {name: gaussian, sigma: 3}
tracker: {policy: chaser}
target: {policy: zigzag, leg: 6}
episode: {max_steps: 200}
