"""What the tests share: helpers that build their inputs."""
