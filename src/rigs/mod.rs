//! The virtual instruments that drive the core: the compression tester and the
//! free-fall rig. They use the core's laws and know nothing of JSON or HTTP.
