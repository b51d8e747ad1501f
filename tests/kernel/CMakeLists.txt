# kernel unit tests are registered here
