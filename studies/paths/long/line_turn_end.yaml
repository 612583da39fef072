# A 20 cm line along +x that must end facing 30 degrees (end_heading_deg).
path: {type: line, length: 0.2, heading_deg: 0}
end_heading_deg: 30
end_tolerance_mm: 10
max_primitives: 80
