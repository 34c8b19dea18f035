flux { plugin roe; limiter koren; entropy_fx 0.1 }
