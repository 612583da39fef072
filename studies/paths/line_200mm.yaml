# Fig. 6: a 20 cm straight line along +x.
path: {type: line, length: 0.2, heading_deg: 0}
end_tolerance_mm: 10
max_primitives: 60
