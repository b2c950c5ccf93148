# The suite's standard localizers: every scenario that names none compares these.
# Parameters are the localizers crate's (Nav2 AMCL names where they exist); unnamed ones keep
# their defaults (see localizers/src/spec.rs).
localizers:
  - name: mcl
    spec: {type: mcl, max_particles: 1000}
  - name: amcl
    spec: {type: amcl, max_particles: 2000, min_particles: 300}
  - name: amcl_from_sensor
    spec: {type: amcl, max_particles: 2000, min_particles: 300, injector: from_sensor}
  - name: mixture_mcl
    spec: {type: mixture_mcl, max_particles: 1000}
  - name: grid
    spec: {type: grid}
