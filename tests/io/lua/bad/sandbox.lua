-- sandbox.lua: the io library is not there
f = io.open('/etc/passwd')
