# perigee-cli (see the CLI work)
