# oracle tests are registered here
