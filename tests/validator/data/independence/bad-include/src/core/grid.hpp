// stand-in for a solver header
#pragma once
