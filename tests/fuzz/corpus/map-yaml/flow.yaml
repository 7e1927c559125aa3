{image: house_truth.pgm, resolution: 1e-3, origin: [1e3, -2, 3.14], occupied_thresh: 1, free_thresh: 0, extra: [a, {b: c}]}
