"""Protocol peers for integration tests: real wire formats on 127.0.0.1, real client libraries."""
