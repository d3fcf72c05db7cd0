a: &x [1, 2]
name: *x
segments: [[[[[]]]]]
