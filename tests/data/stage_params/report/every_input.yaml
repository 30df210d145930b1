# A report over every kind of input, all pipeline steps ({from: STEP}): parsing needs no files.
title: Skew-wind study
aggregate: {from: risk}
vbi: {from: crossing}
vehicle: truck
wind: {from: wind}
modal: {from: bridge}
buffeting: {from: response}
extra_steps: [{from: truck}, {from: road}]
spectra: {node: 12, pair: [12, 13], segment_s: 20, overlap: 0.5}
