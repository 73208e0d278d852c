#pragma once
// placeholder (issue 9)
