# The smallest report: one input, every other key at its default.
modal: {from: bridge}
