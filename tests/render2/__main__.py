import sys

from tests.render2.record import main

sys.exit(main())
