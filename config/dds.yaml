# DDS settings of every ildvs process and tool (shared/dds/settings.hpp is the schema). One file, so the controller,
# perception and the operator tools cannot disagree on the domain or on QoS that must match.
domain_id: 0                              # 0..232; processes on different domains never see each other
cyclone_config: cyclonedds-loopback.xml   # relative to this file; cyclonedds-network.xml for a real network
qos:
  features_deadline_ms: 100   # a features sample at least this often (3 frames at 30 Hz), else "deadline missed"
  features_lease_ms: 500      # perception liveliness: reported dead after this long without a sign of life
  status_deadline_ms: 100     # the controller publishes status at >= 50 Hz
security:
  enabled: false              # true: DDS Security (authentication, access control, encryption; docs/dds.md)
  dir: security               # relative to this file; made by `ildvs security init DIR`
  allow_unsecured_network: false  # off and a networked cyclone_config: refuse to start (true: run, with a warning)
